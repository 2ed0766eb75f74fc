# range: a coordinate far beyond any creature (1e300 cm) makes the bounds meaningless
version: 1
scene:
  - kind: point
    radius: 1
    centre: [1e300, 0, 0]
