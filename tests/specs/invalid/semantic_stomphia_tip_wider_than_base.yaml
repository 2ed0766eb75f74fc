# semantic: the tentacle tip radius (0.2) is wider than its base radius (0.1)
version: 1
scene:
  - kind: stomphia_coccinea
    name: anemone
    tentacles:
      base_radius: 0.1
      tip_radius: 0.2
