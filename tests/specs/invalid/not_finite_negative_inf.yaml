# not finite: the taper rate is -.inf
version: 1
scene:
  - kind: taper
    rate: -.inf
    child:
      kind: point
      radius: 1
