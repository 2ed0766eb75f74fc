# enum: the kind 'cylnder' is a misspelt 'cylinder'
version: 1
scene:
  - kind: cylnder
    height: 4
    radius: 1
    rounding: 0.2
