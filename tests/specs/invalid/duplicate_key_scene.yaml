# duplicate key: a second top-level 'scene' (meant to add an item to the first)
version: 1
scene:
  - kind: point
    name: ball
    radius: 1
scene:
  - kind: point
    name: second
    radius: 2
