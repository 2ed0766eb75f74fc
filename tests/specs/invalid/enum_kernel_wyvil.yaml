# enum: the kernel 'wyvil' is a misspelt 'wyvill'
version: 1
scene:
  - kind: point
    radius: 1
    kernel: wyvil
