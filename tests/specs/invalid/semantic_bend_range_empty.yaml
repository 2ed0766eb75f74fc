# semantic: the bend range [2, 2] is empty: its low end equals its high end
version: 1
scene:
  - kind: bend
    name: arc
    angle: 45
    range: [2, 2]
    child:
      kind: segment
      a: [0, 0, 0]
      b: [0, 4, 0]
      radius: 0.2
