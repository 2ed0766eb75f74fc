# semantic: the cylinder's rounding (1) is not smaller than its radius (1)
version: 1
scene:
  - kind: cylinder
    name: post
    height: 4
    radius: 1
    rounding: 1
