# empty: the file holds only comments, no document
# version: 1
# scene: []
