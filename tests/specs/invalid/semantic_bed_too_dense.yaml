# semantic: more instances than the substrate's surface holds (the error says how many fit)
version: 1
units: cm
scene:
  - {kind: point, name: rock, radius: 10}
  - kind: bed
    onto: rock
    species:
      - name: knob
        template: {kind: point, radius: 0.5, centre: [0, 0.5, 0]}
        density: 20000
