# syntax: two keys written on one line without a flow mapping
version: 1
scene:
  - kind: point radius: 1
