# Fuzz seed: every pattern, each with its options.
version: 1
seed: 3
scene:
  - kind: ring
    count: 6
    radius: 2
    start_angle: 15
    orient: false
    child: {kind: point, radius: 0.3}
  - kind: grid
    counts: [3, 2, 1]
    spacing: [1, 1.5, 0]
    centre: [0, 4, 0]
    child: {kind: point, radius: 0.3}
  - kind: phyllotaxis
    profile: [[2, 0], [1.5, 1], [0, 1.5]]
    size: 0.2
    cycles: [5, 8]
    cycle_scale: [1, 0.9]
    irregularity: 0.2
    child: {kind: point, radius: 0.2}
  - kind: scatter
    spacing: 0.6
    method: grid
    count: 20
    inset: [0, 0.1]
    onto: {kind: point, radius: 2, centre: [8, 0, 0]}
    child: {kind: cone, a: [0, 0, 0], b: [0, 0.5, 0], radius_a: 0.1, radius_b: 0.02}
    vary:
      - {field: /b/1, min: 0.3, max: 0.7}
