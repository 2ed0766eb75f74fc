# alias: '*ring_colour' refers to an anchor that is never defined
version: 1
scene:
  - kind: circle
    name: ring
    ring_radius: 2
    radius: 0.3
    colour: *ring_colour
