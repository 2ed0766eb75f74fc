# Two keys at the same time on one track.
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
      keys:
        - {time: 0, value: 0}
        - {time: 1, value: 60}
        - {time: 1, value: -60}
