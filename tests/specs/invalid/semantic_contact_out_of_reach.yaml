# semantic: two items in contact whose fields cannot reach each other
version: 1
scene:
  - {kind: point, name: anemone, radius: 1}
  - {kind: point, name: star, radius: 1, centre: [10, 0, 0]}
contact:
  - between: [anemone, star]
