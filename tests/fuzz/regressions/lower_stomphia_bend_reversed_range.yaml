# regression: a column this short gave the global bend a reversed range (lo > hi) and was accepted
version: 1
scene:
  - kind: stomphia_coccinea
    body: {height: 0.62, base_radius: 1.3}
    bend: {angle: 10}
