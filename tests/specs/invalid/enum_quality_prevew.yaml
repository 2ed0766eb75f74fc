# enum: the quality 'prevew' is a misspelt 'preview'
version: 1
mesh:
  quality: prevew
scene:
  - kind: point
    radius: 1
