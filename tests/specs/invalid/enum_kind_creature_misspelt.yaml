# enum: 'stomphia_cocinea' misses a 'c' of 'stomphia_coccinea'
version: 1
scene:
  - kind: stomphia_cocinea
    name: anemone
