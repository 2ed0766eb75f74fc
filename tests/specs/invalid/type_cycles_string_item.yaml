# type: one tentacle cycle count is a quoted string
version: 1
scene:
  - kind: stomphia_coccinea
    tentacles:
      cycles: [6, 12, "18", 36]
