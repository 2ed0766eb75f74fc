# semantic: the taper's scale 1 + rate * y reaches zero inside the rod (rate -1, rod up to y = 4)
version: 1
scene:
  - kind: taper
    name: spike
    rate: -1
    child:
      kind: segment
      a: [0, 0, 0]
      b: [0, 4, 0]
      radius: 0.5
