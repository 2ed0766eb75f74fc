# yaml-language-server: $schema=../schema/reef.schema.json
# The anemone's body bent through 270 degrees (paper, figure 8): the global bend sits above
# the tentacles in the hierarchy, so they stay attached with the structure intact. The
# column is extended, as in the elongation phase of section 4, so that the bend never folds
# the column onto itself.
version: 1
units: cm
seed: 8
mesh:
  quality: preview
scene:
  - kind: stomphia_coccinea
    name: stomphia_coccinea_bent
    transform:
      rotate: [0, 45, 0]
    body:
      height: 7.5
      column_radius: 0.55
    bend:
      angle: 270
