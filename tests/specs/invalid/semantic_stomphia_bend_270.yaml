# semantic: a 270 degree bend folds the default anemone's column onto itself
version: 1
scene:
  - kind: stomphia_coccinea
    name: anemone
    bend:
      angle: 270
