# syntax: the colon after 'radius' is missing
version: 1
scene:
  - kind: point
    name: ball
    radius 1
