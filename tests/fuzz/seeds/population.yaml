#!population
1-5,9
2/3
out/{name}-{seed}.glb
version: 1
seed: 2
scene:
  - {kind: point, radius: 1}
