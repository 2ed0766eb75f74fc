# yaml-language-server: $schema=../schema/reef.schema.json
# The second leather star of the paper (figure 13): a smoother skin with only a few bumps,
# added at the centre at random angles and radii, and slightly bent legs.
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
      length: 10.5
      bend: 14
      tip_lift: 30
    bumps:
      layout: centre
      count: 16
      radius: 0.45
      inset: 0.6
