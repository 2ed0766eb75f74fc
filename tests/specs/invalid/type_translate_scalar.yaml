# type: translate takes [x, y, z], not a single number
version: 1
scene:
  - kind: point
    name: ball
    radius: 1
    transform:
      translate: 5
