# semantic: an item in contact with itself
version: 1
scene:
  - {kind: point, name: anemone, radius: 1}
  - {kind: point, name: star, radius: 1, centre: [1.5, 0, 0]}
contact:
  - between: [star, star]
