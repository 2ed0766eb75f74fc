# `pieces` counts what a whole scene item meshes to: a node inside an item has none.
version: 1
scene:
  - kind: union
    name: pair
    children:
      - {kind: point, radius: 1}
      - {kind: point, radius: 1, centre: [6, 0, 0], pieces: 1}
