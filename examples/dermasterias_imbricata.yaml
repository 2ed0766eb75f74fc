# yaml-language-server: $schema=../schema/reef.schema.json
# Dermasterias imbricata, the leather star, with its bump texture (paper, section 5.2
# and figures 11 and 12): five slightly webbed cone arms on a high disk, point-primitive
# bumps moved onto the surface and pushed in by seeded offsets.
version: 1
units: cm
seed: 12
mesh:
  quality: preview
scene:
  - kind: dermasterias_imbricata
    name: dermasterias_imbricata
    arms:
      count: 5
      length: 10
    bumps:
      layout: grid
      density: 2.5
