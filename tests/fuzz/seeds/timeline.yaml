# Fuzz seed: a small timeline over raw nodes, its tracks at scalar and vector pointers.
version: 1
scene:
  - kind: point
    name: ball
    radius: 1
    transform: {translate: [0, 0, 0]}
  - kind: segment
    name: rod
    a: [3, 0, 0]
    b: [3, 2, 0]
    radius: 0.3
timeline:
  name: wobble
  fps: 2
  phases:
    - {name: rise, duration: 1}
    - {name: fall, duration: 1.5}
  tracks:
    - pointer: /scene/0/radius
      interpolation: smooth
      keys: [{time: 0, value: 1}, {time: 1, value: 1.4}, {time: 2.5, value: 1}]
    - pointer: /scene/1/b/1
      interpolation: linear
      keys: [{time: 0, value: 2}, {time: 2, value: 3}]
