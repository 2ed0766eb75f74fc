# missing: a bend without the 'child' it deforms
version: 1
scene:
  - kind: bend
    name: arc
    angle: 90
    range: [0, 4]
