# missing: the spec has no 'version'
units: cm
scene:
  - kind: point
    radius: 1
