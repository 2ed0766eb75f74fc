# unknown key: 'opacity' is not a node property at all (nothing close to suggest)
version: 1
scene:
  - kind: point
    radius: 1
    opacity: 0.5
