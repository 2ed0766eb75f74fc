# A key at 2.5 s on a 2 s timeline.
version: 1
units: cm
mesh: {quality: draft}
scene:
  - kind: stomphia_coccinea
    name: anemone
timeline:
  fps: 2
  phases:
    - {name: contract, duration: 1}
    - {name: expand, duration: 1}
  tracks:
    - pointer: /scene/0/bend/angle
      keys: [{time: 0, value: 0}, {time: 2.5, value: 60}]
