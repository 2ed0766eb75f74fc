# Fuzz seed: anchors and aliases reused across nodes.
version: 1
scene:
  - kind: union
    children:
      - &ball {kind: point, radius: &r 0.5}
      - {kind: point, centre: &c [1, 0, 0], radius: *r}
      - {kind: segment, a: *c, b: [1, 2, 0], radius: *r}
      - *ball
