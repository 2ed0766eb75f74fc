# alias: the alias is used before the anchor it names is defined
version: 1
scene:
  - kind: point
    name: a
    radius: *r
  - kind: point
    name: b
    radius: &r 1
