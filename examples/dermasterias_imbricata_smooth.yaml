# yaml-language-server: $schema=../schema/reef.schema.json
# The second leather star of the paper (figure 13): a smoother skin with only a few bumps,
# added at the centre at random angles and radii, and slightly bent legs, each arm bent
# by its own amount.
version: 1
units: cm
seed: 13
mesh:
  quality: preview
scene:
  - kind: dermasterias_imbricata
    name: dermasterias_imbricata_smooth
    arms:
      count: 5
      length: {min: 9.8, max: 11.2}
      bend: {min: 6, max: 22}
      tip_lift: {min: 30, max: 48}
    bumps:
      layout: centre
      count: 16
      radius: 0.45
      inset: 0.6
