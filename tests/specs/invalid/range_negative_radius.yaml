# range: a radius must be positive, found -1
version: 1
scene:
  - kind: point
    name: ball
    radius: -1
