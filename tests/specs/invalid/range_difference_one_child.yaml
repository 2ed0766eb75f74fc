# length: a difference needs at least two children (what to keep, what to take away)
version: 1
scene:
  - kind: difference
    name: cut
    children:
      - kind: point
        radius: 1
