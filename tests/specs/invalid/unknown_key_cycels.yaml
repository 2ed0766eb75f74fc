# unknown key: 'cycels' has two letters swapped ('cycles')
version: 1
scene:
  - kind: stomphia_coccinea
    tentacles:
      cycels: [6, 10, 16, 32]
