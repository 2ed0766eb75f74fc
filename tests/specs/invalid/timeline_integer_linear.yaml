# The tentacle count of a cycle is an integer, keyed with linear interpolation.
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
    - pointer: /scene/0/tentacles/cycles/3
      keys: [{time: 0, value: 36}, {time: 2, value: 24}]
