# missing: a scene item without 'kind'
version: 1
scene:
  - name: ball
    radius: 1
