# semantic: the anemone's column (radius 1.8) is wider than its upper disk (radius 1.5)
version: 1
scene:
  - kind: stomphia_coccinea
    name: anemone
    body:
      disk_radius: 1.5
      column_radius: 1.8
