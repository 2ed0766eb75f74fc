# A creature is always one piece: `pieces` on one accepts only 1.
version: 1
scene:
  - kind: stomphia_coccinea
    name: anemone
    pieces: 2
