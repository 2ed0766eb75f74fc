# semantic: a species whose footprint is larger than the whole substrate
version: 1
units: cm
scene:
  - {kind: point, name: pebble, radius: 2}
  - kind: bed
    onto: pebble
    species:
      - name: star
        template: {kind: dermasterias_imbricata}
        count: 1
