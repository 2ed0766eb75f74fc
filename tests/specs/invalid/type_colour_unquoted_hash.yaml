# type: an unquoted #rrggbb starts a comment, so the colour is null
version: 1
scene:
  - kind: point
    name: ball
    radius: 1
    colour: #ff8800
