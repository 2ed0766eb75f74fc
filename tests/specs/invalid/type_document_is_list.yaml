# type: the document is a bare list of items; it must be a mapping with version and scene
- kind: point
  radius: 1
