# not finite: the translate holds .inf
version: 1
scene:
  - kind: point
    name: ball
    radius: 1
    transform:
      translate: [0, .inf, 0]
