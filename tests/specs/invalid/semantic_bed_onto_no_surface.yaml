# semantic: a bed on an item that has no surface (an intersection of two balls that never meet)
version: 1
units: cm
scene:
  - kind: intersection
    name: rock
    children:
      - {kind: point, radius: 1}
      - {kind: point, radius: 1, centre: [10, 0, 0]}
  - kind: bed
    onto: rock
    species:
      - {template: {kind: point, radius: 0.5, centre: [0, 0.5, 0]}, count: 10}
