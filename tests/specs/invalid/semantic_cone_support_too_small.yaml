# semantic: the cone's kernel support (0.5) is smaller than its radius needs
version: 1
scene:
  - kind: cone
    name: horn
    a: [0, 0, 0]
    b: [0, 3, 0]
    radius_a: 1
    radius_b: 0.5
    support: 0.5
