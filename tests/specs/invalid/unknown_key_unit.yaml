# unknown key: top-level 'unit' for 'units'
version: 1
unit: mm
scene:
  - kind: point
    radius: 10
