# range: roughness is a fraction from 0 to 1, found 1.5
version: 1
output:
  roughness: 1.5
scene:
  - kind: point
    radius: 1
