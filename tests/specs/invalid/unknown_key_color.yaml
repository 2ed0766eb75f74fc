# unknown key: American 'color' for 'colour'
version: 1
scene:
  - kind: point
    name: ball
    radius: 1
    color: "#ff8800"
