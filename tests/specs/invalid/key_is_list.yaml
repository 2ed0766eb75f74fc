# key: a flow list used as a mapping key
version: 1
scene:
  - kind: point
    [radius]: 1
