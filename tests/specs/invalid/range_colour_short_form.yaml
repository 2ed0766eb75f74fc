# format: colours are #rrggbb; the CSS short form #f80 is not accepted
version: 1
scene:
  - kind: point
    name: ball
    radius: 1
    colour: "#f80"
