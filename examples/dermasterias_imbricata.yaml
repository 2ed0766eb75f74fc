# yaml-language-server: $schema=../schema/reef.schema.json
# Dermasterias imbricata, the leather star, with its bump texture (paper, section 5.2
# and figures 11 and 12): five slightly webbed arms on a high disk, lying flat on the
# substrate, point-primitive bumps moved onto the surface and pushed in by seeded offsets.
# Ranges draw once per arm: no two arms have the same length or lift.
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
      length: {min: 9.4, max: 10.6}
      tip_lift: {min: 25, max: 45}
      bend: {min: -6, max: 6}
    bumps:
      layout: grid
      density: 2.5
