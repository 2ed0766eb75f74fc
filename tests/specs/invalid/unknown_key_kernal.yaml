# unknown key: 'kernal' is a misspelt 'kernel'
version: 1
scene:
  - kind: segment
    a: [0, 0, 0]
    b: [0, 1, 0]
    radius: 0.5
    kernal: soft_objects
