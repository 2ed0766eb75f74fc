# tag: a custom YAML tag '!inch' on the radius, which Reef does not know
version: 1
scene:
  - kind: point
    name: ball
    radius: !inch 2
