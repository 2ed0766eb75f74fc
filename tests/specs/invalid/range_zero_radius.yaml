# range: a segment radius of 0 gives no surface (it must be above 0)
version: 1
scene:
  - kind: segment
    name: rod
    a: [0, 0, 0]
    b: [0, 2, 0]
    radius: 0
