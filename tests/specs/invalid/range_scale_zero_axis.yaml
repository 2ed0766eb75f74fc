# range: a per-axis scale of 0 flattens the node to nothing (and a negative one would mirror it)
version: 1
scene:
  - kind: point
    radius: 1
    transform: {scale: [1, 0, 1]}
