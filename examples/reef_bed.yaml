# yaml-language-server: $schema=../schema/reef.schema.json
# A reef bed: 300 creatures of three kinds on a rock about 1 m across, each its own scene
# item and mesh. The rock is raw nodes: a flattened ball under a `scatter` of lumps summed
# into it (its surface lumpy as a boulder's), cut flat where it sits on the ground. A `bed`
# places the creatures on it by Poisson-disk dart throwing on its surface: none meets
# another, each rests on the rock, turned to the rock's normal (the urchins stand upright),
# and nothing sits under an overhang. The anemones and stars are pressed into the rock
# (`press`): each yields to it, so an anemone's pedal disk and a star's underside follow the
# rock's surface over a patch instead of touching it at a point. The instances are named
# bed/SPECIES/INDEX.
#
# Lighter than the single-creature examples so that the 300 mesh at draft in minutes: the
# anemones have 32 tentacles in three cycles (not 72) at a half to two thirds of natural
# size, the stars bumps only at the centre (the smooth star's), and the urchins fewer, stouter
# spines than examples/sea_urchin.yaml.
version: 1
units: cm
seed: 29
mesh:
  quality: draft
scene:
  - kind: intersection
    name: rock
    children:
      - kind: scatter
        transform: {translate: [0, 12, 0]}
        join: sum
        spacing: 22
        inset: [6, 10]
        onto:
          kind: point
          radius: 50
          colour: "#6f6a60"
          transform: {scale: [1, 0.42, 0.82]}
        child: {kind: point, radius: 12, colour: "#7d776b"}
        vary:
          - {field: /radius, min: 9, max: 15}
      - {kind: cylinder, base: [0, 0, 0], radius: 80, height: 60, rounding: 1}
  - kind: bed
    name: bed
    onto: rock
    species:
      - name: dermasterias_imbricata
        template:
          kind: dermasterias_imbricata
          arms: {count: 5, length: {min: 9.8, max: 11.2}, bend: {min: 6, max: 22}, tip_lift: {min: 30, max: 48}}
          bumps: {layout: centre, count: 12, radius: 0.45, inset: 0.6}
        count: 10
        scale: [0.35, 0.45]
        max_slope: 50
        clearance: 0.5
        press: 0.2
      - name: sea_urchin
        template:
          kind: intersection
          children:
            - kind: scatter
              transform: {translate: [0, 1.9, 0]}
              join: union
              spacing: 0.8
              inset: [0.02, 0.1]
              onto: {kind: point, radius: 2.4, colour: "#2b1029", transform: {scale: [1, 0.66, 1]}}
              child: {kind: cone, a: [0, 0, 0], b: [0, 1.5, 0], radius_a: 0.16, radius_b: 0.05, colour: "#6b2d6a", transform: {rotate: [0, 0, 0]}}
              vary:
                - {field: /b/1, min: 1.1, max: 1.7}
                - {field: /transform/rotate/0, noise: 30, frequency: 1.1}
                - {field: /transform/rotate/2, noise: 30, frequency: 1.1}
            - {kind: cylinder, base: [0, 0, 0], radius: 6, height: 6, rounding: 0.2}
        count: 90
        scale: [0.4, 0.55]
        orient: upright
        max_slope: 50
        clearance: 0.3
      - name: stomphia_coccinea
        template:
          kind: stomphia_coccinea
          tentacles: {cycles: [6, 10, 16]}
        count: 200
        scale: [0.4, 0.55]
        max_slope: 100
        clearance: 0.3
        press: 0.3
        vary:
          - {field: /tentacles/cycles/2, min: 14, max: 18}
          - {field: /colours/column, choose: ["#f5c9a6", "#f0b48c", "#f7d8bd"]}
