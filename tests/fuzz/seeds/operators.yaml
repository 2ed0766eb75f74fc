# Fuzz seed: the blends, CSG and warps, nested.
version: 1
scene:
  - kind: sum
    name: blob
    children:
      - {kind: point, radius: 1}
      - {kind: point, centre: [1.5, 0, 0], radius: 1}
  - kind: ricci_blend
    exponent: 8
    children:
      - {kind: point, radius: 1}
      - {kind: segment, a: [0, 0, 0], b: [2, 0, 0], radius: 0.4}
  - kind: union
    children:
      - {kind: point, radius: 1}
      - kind: intersection
        children:
          - {kind: point, radius: 1.2}
          - {kind: cylinder, height: 2, radius: 1, rounding: 0.1}
  - kind: difference
    colour: "#3366cc"
    children:
      - {kind: cylinder, height: 2, radius: 1, rounding: 0.2}
      - {kind: point, centre: [0, 2, 0], radius: 0.5}
  - kind: bend
    angle: 60
    range: [0, 4]
    child:
      kind: twist
      rate: 30
      child:
        kind: taper
        rate: -0.1
        child: {kind: segment, a: [0, 0, 0], b: [0, 4, 0], radius: 0.3}
