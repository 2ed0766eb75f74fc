# The keyed bend range narrows until the bend folds the shape at 1 s.
version: 1
mesh: {quality: draft}
scene:
  - kind: bend
    name: arch
    angle: 90
    range: [0, 2]
    child: {kind: segment, a: [0, 0, 0], b: [0, 3, 0], radius: 0.3}
timeline:
  fps: 2
  phases:
    - {name: curl, duration: 2}
  tracks:
    - pointer: /scene/0/range/0
      keys: [{time: 0, value: 0}, {time: 2, value: 3}]
