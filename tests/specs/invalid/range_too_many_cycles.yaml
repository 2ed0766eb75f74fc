# length: at most 8 tentacle cycles, found 9
version: 1
scene:
  - kind: stomphia_coccinea
    tentacles:
      cycles: [2, 2, 2, 2, 2, 2, 2, 2, 2]
