# enum: 'high' is not a quality preset (draft, preview or final)
version: 1
mesh:
  quality: high
scene:
  - kind: point
    radius: 1
