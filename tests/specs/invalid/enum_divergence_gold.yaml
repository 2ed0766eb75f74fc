# enum: the divergence angle 'gold' is a misspelt 'golden'
version: 1
scene:
  - kind: stomphia_coccinea
    tentacles:
      divergence_angle: gold
