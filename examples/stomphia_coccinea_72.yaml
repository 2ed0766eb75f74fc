# yaml-language-server: $schema=../schema/reef.schema.json
# Stomphia coccinea with its usual 72 tentacles in cycles of 6, 12, 18 and 36
# (paper, section 5.1 and figure 10), rotated 45 degrees as in the paper's figures.
version: 1
units: cm
seed: 72
mesh:
  quality: preview
scene:
  - kind: stomphia_coccinea
    name: stomphia_coccinea
    transform:
      rotate: [0, 45, 0]
    tentacles:
      cycles: [6, 12, 18, 36]
