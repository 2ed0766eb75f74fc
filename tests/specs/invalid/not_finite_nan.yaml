# not finite: the radius is .nan
version: 1
scene:
  - kind: point
    name: ball
    radius: .nan
