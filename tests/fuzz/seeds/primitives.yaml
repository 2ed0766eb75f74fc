# Fuzz seed: every primitive, with names, transforms, colours and kernels.
version: 1
units: mm
seed: 7
mesh: {quality: draft, surface_error: 0.002, facet_size: 0.05, facet_angle: 25, max_triangles: 20000}
output: {transmission: true, roughness: 0.3}
scene:
  - kind: point
    name: ball
    centre: [0, 1, 0]
    radius: 1
    kernel: soft_objects
    colour: "#ff8800"
  - kind: segment
    name: capsule
    a: [0, 0, 0]
    b: [0, 2, 0]
    radius: 0.5
    transform: {translate: [3, 0, 0], rotate: [0, 45, 10], scale: 2}
  - kind: cone
    a: [0, 0, 0]
    b: [0, 3, 0]
    radius_a: 1
    radius_b: 0.4
    support: 0
  - kind: circle
    centre: [0, 0, 0]
    normal: [0, 1, 0]
    ring_radius: 2
    radius: 0.3
    transform: {scale: [1, 0.5, 1]}
  - kind: disk
    radius: 2
    thickness: 0.4
    normal: [1, 0, 0]
  - kind: cylinder
    base: [0, 0, 0]
    axis: [0, 1, 0]
    height: 3
    radius: 1
    rounding: 0.2
