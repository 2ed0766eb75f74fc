# type: the seed must be an integer, not 1.5
version: 1
seed: 1.5
scene:
  - kind: point
    radius: 1
