# range: a tentacle cycle holds at least one tentacle, found 0
version: 1
scene:
  - kind: stomphia_coccinea
    tentacles:
      cycles: [6, 0, 18, 36]
