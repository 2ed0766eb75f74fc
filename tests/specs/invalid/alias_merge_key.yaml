# alias: a YAML 1.1 merge key (<<: *base) to reuse an item; YAML 1.2 has no merge keys, so Reef refuses the <<
version: 1
scene:
  - &base
    kind: point
    radius: 1
  - <<: *base
    name: second
