# yaml-language-server: $schema=../schema/reef.schema.json
# The anemone's body bent through 270 degrees (paper, figure 8): the global bend sits above
# the tentacles in the hierarchy, so they stay attached with the structure intact.
# A 270 degree curl of the usual 3.5 cm column cannot fit: a column 1.4 cm across needs
# about 4.6 cm of its length for the curl alone. So this is the anemone of the elongation
# phase of section 4 ("the column elongates"), its column drawn out to 12 cm and thinned
# to 0.7 cm. Its top turns aside by 70 degrees first: a crown curled through 270 degrees
# would otherwise look straight back at its own column, and press its tentacles into it.
version: 1
units: cm
seed: 13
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
