# semantic: the rounding (0.8) is more than half the cylinder's height (1)
version: 1
scene:
  - kind: cylinder
    name: puck
    height: 1
    radius: 3
    rounding: 0.8
