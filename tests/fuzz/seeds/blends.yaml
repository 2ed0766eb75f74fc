# Fuzz seed: the controlled blend (with its blend graph) and the precise contact.
version: 1
scene:
  - kind: controlled_blend
    edges: [[0, 1], [1, 2]]
    children:
      - {kind: point, radius: 1}
      - {kind: point, centre: [1.5, 0, 0], radius: 1}
      - {kind: point, centre: [3, 0, 0], radius: 1}
  - kind: precise_contact
    band: 0.2
    children:
      - {kind: point, radius: 1}
      - {kind: point, centre: [1.8, 0, 0], radius: 1}
