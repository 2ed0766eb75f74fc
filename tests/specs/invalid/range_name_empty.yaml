# length: an empty name
version: 1
scene:
  - kind: point
    name: ""
    radius: 1
