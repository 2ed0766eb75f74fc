# semantic: a turn of 180 degrees does not fit on a column of 2 cm
version: 1
scene:
  - kind: stomphia_coccinea
    name: anemone
    body:
      height: 2
      column_radius: 0.9
    bend:
      turn: 180
