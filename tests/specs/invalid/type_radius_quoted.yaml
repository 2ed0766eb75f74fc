# type: the radius is quoted, so it is a string, not a number
version: 1
scene:
  - kind: point
    name: ball
    radius: "1.5"
