# limit: a bed whose count takes the scene past its limit of 10000 items
version: 1
units: cm
scene:
  - {kind: point, name: rock, radius: 100}
  - kind: bed
    onto: rock
    species:
      - {name: knob, template: {kind: point, radius: 0.5, centre: [0, 0.5, 0]}, count: 12000}
