# type: scene is left empty (null) instead of holding a list of items
version: 1
units: cm
scene:
