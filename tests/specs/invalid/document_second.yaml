# document: a second YAML document after '---'; a spec is a single document
version: 1
scene:
  - kind: point
    name: ball
    radius: 1
---
version: 1
scene:
  - kind: point
    name: other
    radius: 2
