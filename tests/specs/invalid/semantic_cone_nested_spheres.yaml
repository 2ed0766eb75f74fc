# semantic: the cone's end spheres nest: its length (0.5) is less than the difference of its radii (1 - 0.2)
version: 1
scene:
  - kind: cone
    name: horn
    a: [0, 0, 0]
    b: [0, 0.5, 0]
    radius_a: 1
    radius_b: 0.2
