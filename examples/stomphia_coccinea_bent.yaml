# yaml-language-server: $schema=../schema/reef.schema.json
# The anemone's body bent through 270 degrees (paper, figure 8): the global bend sits above
# the tentacles in the hierarchy, so they stay attached with the structure intact. The
# column is extended, as in the elongation phase of section 4, so that the curl never
# folds it onto itself, and its top turns aside by 70 degrees first: a crown curled
# through 270 degrees would otherwise look straight back at its own column.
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
      height: 12
      column_radius: 0.7
    bend:
      angle: 270
      turn: 70
