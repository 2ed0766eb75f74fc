# Fuzz seed: two items pressed together by a contact list.
version: 1
scene:
  - {kind: point, name: left, radius: 1, centre: [0, 0, 0]}
  - {kind: point, name: right, radius: 1, centre: [1.8, 0, 0]}
contact:
  - between: [left, right]
