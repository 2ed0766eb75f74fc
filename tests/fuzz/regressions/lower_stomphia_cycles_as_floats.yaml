# regression: tentacle cycles written 6.0 (an integer to the schema) were read as 0 tentacles
version: 1
scene:
  - kind: stomphia_coccinea
    tentacles: {cycles: [6.0, 12]}
