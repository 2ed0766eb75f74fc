# not finite: 1e999 overflows a double
version: 1
scene:
  - kind: point
    name: ball
    radius: 1e999
