# semantic: the mouth slit (length 3) does not fit in the upper disk (radius 1.5)
version: 1
scene:
  - kind: stomphia_coccinea
    name: anemone
    mouth:
      length: 3
