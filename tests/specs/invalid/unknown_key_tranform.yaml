# unknown key: 'tranform' is a misspelt 'transform'
version: 1
scene:
  - kind: stomphia_coccinea
    tranform:
      rotate: [0, 45, 0]
