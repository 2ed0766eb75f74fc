# yaml-language-server: $schema=../schema/reef.schema.json
# Stomphia coccinea with 64 tentacles in cycles of 6, 10, 16 and 32 (paper, figure 9),
# rotated 45 degrees as in the paper's figures.
version: 1
units: cm
seed: 64
mesh:
  quality: preview
scene:
  - kind: stomphia_coccinea
    name: stomphia_coccinea_64
    transform:
      rotate: [0, 45, 0]
    tentacles:
      cycles: [6, 10, 16, 32]
