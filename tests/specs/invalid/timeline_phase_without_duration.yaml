# A phase without its duration.
version: 1
scene:
  - kind: point
    radius: 1
timeline:
  phases:
    - {name: grow}
