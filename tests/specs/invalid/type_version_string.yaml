# type: the version is the number 1, not the string "1"
version: "1"
scene:
  - kind: point
    radius: 1
