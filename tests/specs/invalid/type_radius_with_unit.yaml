# type: the radius carries a unit suffix; units belong in 'units', sizes are plain numbers
version: 1
units: cm
scene:
  - kind: point
    name: ball
    radius: 2cm
