# The pointer names a scene item that does not exist.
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
    - pointer: /scene/3/body/height
      keys: [{time: 0, value: 3.5}]
