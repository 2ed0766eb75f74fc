# unknown key: 'radus' is a misspelt 'radius', which is then missing
version: 1
scene:
  - kind: point
    radus: 1
