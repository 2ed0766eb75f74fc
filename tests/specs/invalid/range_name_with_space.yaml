# format: a node name may not contain spaces
version: 1
scene:
  - kind: point
    name: my ball
    radius: 1
