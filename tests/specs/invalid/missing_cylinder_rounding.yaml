# missing: a cylinder needs 'rounding'
version: 1
scene:
  - kind: cylinder
    name: post
    height: 4
    radius: 1
