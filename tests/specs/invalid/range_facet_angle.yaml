# range: facet_angle is at most 30 degrees, found 45
version: 1
mesh:
  quality: final
  facet_angle: 45
scene:
  - kind: point
    radius: 1
