# length: rotate takes three angles [x, y, z], found two
version: 1
scene:
  - kind: stomphia_coccinea
    transform:
      rotate: [0, 45]
