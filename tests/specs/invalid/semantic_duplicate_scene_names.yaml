# semantic: two scene items share the name 'ball'
version: 1
scene:
  - kind: point
    name: ball
    radius: 1
  - kind: point
    name: ball
    radius: 1
    centre: [3, 0, 0]
