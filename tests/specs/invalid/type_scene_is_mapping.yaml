# type: scene must be a list of items, not a single mapping
version: 1
scene:
  kind: point
  name: ball
  radius: 1
