# A phase of 1.1 s at 4 fps is not a whole number of frames.
version: 1
scene:
  - kind: point
    radius: 1
timeline:
  fps: 4
  phases:
    - {name: grow, duration: 1.1}
  tracks:
    - pointer: /scene/0/radius
      keys: [{time: 0, value: 1}, {time: 1, value: 2}]
