# semantic: declared bounds whose max does not exceed their min on every axis
version: 1
mesh:
  bounds:
    min: [-1, -1, -1]
    max: [1, -1, 1]
scene:
  - kind: point
    radius: 1
