# semantic: a 270 degree bend over a 1 unit range folds a thick rod onto itself
version: 1
scene:
  - kind: bend
    name: knot
    angle: 270
    range: [0, 1]
    child:
      kind: segment
      a: [0, 0, 0]
      b: [0, 4, 0]
      radius: 1
