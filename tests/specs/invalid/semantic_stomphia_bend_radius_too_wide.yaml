# semantic: a curl of radius 3 through 270 degrees needs a column far taller than this one
version: 1
scene:
  - kind: stomphia_coccinea
    name: anemone
    body:
      height: 6
      column_radius: 0.6
    bend:
      angle: 270
      radius: 3
