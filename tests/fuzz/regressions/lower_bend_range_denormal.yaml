# regression: a bend over a range 1e-320 wide had an infinite rate: NaN cast to int in Bend deform_bounds (UBSan)
version: 1
scene:
  - kind: bend
    angle: 90
    range: [0, 1e-320]
    child: {kind: point, radius: 1}
