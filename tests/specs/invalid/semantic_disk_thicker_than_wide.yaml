# semantic: the disk is thicker (3) than it is wide (radius 1)
version: 1
scene:
  - kind: disk
    name: slab
    radius: 1
    thickness: 3
