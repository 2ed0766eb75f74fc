# regression: an edge index of 2^32 wrapped round to child 0 and was accepted
version: 1
scene:
  - kind: controlled_blend
    edges: [[4294967296, 1]]
    children: [{kind: point, radius: 1}, {kind: point, centre: [1.5, 0, 0], radius: 1}]
