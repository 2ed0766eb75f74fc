# syntax: the flow list after translate is never closed with ']'
version: 1
scene:
  - kind: point
    name: ball
    radius: 1
    transform:
      translate: [0, 1, 2
