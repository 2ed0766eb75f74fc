# Two tracks drive the column height.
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
    - pointer: /scene/0/body/height
      keys: [{time: 0, value: 3.5}]
    - pointer: /scene/0/body/height
      keys: [{time: 1, value: 2}]
