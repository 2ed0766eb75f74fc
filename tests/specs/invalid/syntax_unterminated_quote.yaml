# syntax: the double-quoted name is never closed
version: 1
scene:
  - kind: point
    name: "ball
    radius: 1
