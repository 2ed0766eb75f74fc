# unknown key: 'qualty' in mesh is a misspelt 'quality'
version: 1
mesh: {qualty: final}
scene:
  - kind: point
    radius: 1
