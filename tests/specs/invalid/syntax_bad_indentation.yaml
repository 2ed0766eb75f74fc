# syntax: 'radius' is indented less than 'kind', so it leaves the scene item's mapping
version: 1
scene:
  - kind: point
    name: ball
   radius: 1
