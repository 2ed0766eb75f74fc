# type: children must be a list of nodes, not one node
version: 1
scene:
  - kind: sum
    name: pair
    children:
      kind: point
      radius: 1
