# range: a bend angle is at most 270 degrees, found 360
version: 1
scene:
  - kind: bend
    name: arc
    angle: 360
    range: [0, 4]
    child:
      kind: segment
      a: [0, 0, 0]
      b: [0, 4, 0]
      radius: 0.2
