# version: the version is 1, not 1.1
version: 1.1
scene:
  - kind: point
    radius: 1
