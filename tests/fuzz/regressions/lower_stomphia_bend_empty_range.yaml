# regression: this column leaves the global bend an empty range (hi == lo): infinite rate, NaN cast to int in deform_bounds
version: 1
scene:
  - kind: stomphia_coccinea
    body: {height: 1.17, base_radius: 1.3}
    bend: {angle: 10}
