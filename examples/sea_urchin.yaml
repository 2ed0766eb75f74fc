# yaml-language-server: $schema=../schema/reef.schema.json
# A purple sea urchin (Strongylocentrotus purpuratus), a neighbour of Stomphia and
# Dermasterias in the tide pools of the north-east Pacific, written from raw nodes and
# patterns alone: an oblate test (shell) with spines scattered over it by the paper's
# surface search, each pushed a little in and blended with the shell but never with its
# neighbours (join: controlled), their lengths drawn per spine.
version: 1
units: cm
seed: 11
mesh:
  quality: preview
scene:
  - kind: scatter
    name: sea_urchin
    transform: {translate: [0, 1.6, 0]}
    join: controlled
    spacing: 0.5
    inset: [0.02, 0.1]
    onto:
      kind: point
      radius: 2.4
      colour: "#4a1d46"
      transform: {scale: [1, 0.68, 1]}
    child:
      kind: cone
      a: [0, 0, 0]
      b: [0, 1.8, 0]
      radius_a: 0.1
      radius_b: 0.022
      colour: "#6a2c66"
    vary:
      - {field: /b/1, min: 1.3, max: 2.1}
      - {field: /radius_a, min: 0.08, max: 0.12}
