# syntax: the scene item is indented with a tab, which YAML forbids
version: 1
scene:
  - kind: point
	radius: 1
