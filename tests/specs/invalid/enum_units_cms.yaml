# enum: the units 'cms' is not one of mm, cm, m
version: 1
units: cms
scene:
  - kind: point
    radius: 1
