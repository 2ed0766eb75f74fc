# semantic: a contact names a scene item that does not exist ('sea_star' for 'star')
version: 1
scene:
  - {kind: point, name: anemone, radius: 1}
  - {kind: point, name: star, radius: 1, centre: [1.5, 0, 0]}
contact:
  - between: [anemone, sea_star]
