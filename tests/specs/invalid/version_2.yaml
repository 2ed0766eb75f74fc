# version: version 2 does not exist; 1 is the only spec version
version: 2
scene:
  - kind: point
    radius: 1
