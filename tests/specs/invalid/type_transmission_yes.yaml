# type: 'yes' is a string in YAML 1.2, not the boolean true
version: 1
output:
  transmission: yes
scene:
  - kind: point
    radius: 1
