# missing: the spec has no 'scene'
version: 1
units: cm
seed: 7
