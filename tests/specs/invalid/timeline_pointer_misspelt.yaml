# The pointer misspells 'height'.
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
    - pointer: /scene/0/body/heigth
      keys: [{time: 0, value: 3.5}, {time: 1, value: 1.5}]
