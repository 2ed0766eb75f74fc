# type: a scene item is written as a bare kind name instead of a mapping
version: 1
scene:
  - point
