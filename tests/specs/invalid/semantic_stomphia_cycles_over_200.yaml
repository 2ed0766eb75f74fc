# semantic: the tentacle cycles add up to 210, above the limit of 200
version: 1
scene:
  - kind: stomphia_coccinea
    name: anemone
    tentacles:
      cycles: [10, 50, 150]
