# semantic: the bend range is written high to low: [4, 0]
version: 1
scene:
  - kind: bend
    name: arc
    angle: 90
    range: [4, 0]
    child:
      kind: segment
      a: [0, 0, 0]
      b: [0, 4, 0]
      radius: 0.2
