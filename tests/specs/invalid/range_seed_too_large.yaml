# range: the seed is a 32-bit unsigned integer; 4294967296 is one too many
version: 1
seed: 4294967296
scene:
  - kind: point
    radius: 1
