# length: the scene list is empty
version: 1
scene: []
