# duplicate key: 'radius' is given twice in one item
version: 1
scene:
  - kind: point
    name: ball
    radius: 1
    radius: 2
