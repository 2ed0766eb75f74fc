# semantic: a bed's onto names no scene item ('rok' for 'rock')
version: 1
units: cm
scene:
  - {kind: point, name: rock, radius: 10}
  - kind: bed
    onto: rok
    species:
      - {template: {kind: point, radius: 0.5, centre: [0, 0.5, 0]}, count: 10}
