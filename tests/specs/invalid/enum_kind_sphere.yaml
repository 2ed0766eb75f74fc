# enum: there is no 'sphere' kind; a sphere is a 'point' primitive
version: 1
scene:
  - kind: sphere
    radius: 1
