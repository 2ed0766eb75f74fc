# Fuzz seed: a Stomphia coccinea with every option written out.
version: 1
units: cm
seed: 3
scene:
  - kind: stomphia_coccinea
    name: anemone
    seed: 5
    transform: {translate: [0, 0, 0], rotate: [0, 45, 0], scale: 1}
    body: {height: 3.5, base_radius: 2.5, disk_radius: 1.5, column_radius: 1.1, base_irregularity: 0.12}
    mouth: {length: 0.7, width: 0.12}
    tentacles:
      cycles: [6, 10, 16]
      divergence_angle: golden
      length: 1.1
      inner_length: 1.4
      base_radius: 0.1
      tip_radius: 0.035
      tip_fraction: 0.3
      irregularity: 0.2
      margin_bend: 120
      inner_bend: 70
      random_bend: 45
    bend: {angle: 90}
    colours: {column: "#f5c9a6", column_patch: "#e5662e", disk: "#f2ddc8", disk_patch: "#ea7a3a",
              tentacle: "#f7f3ec", ring: "#e4572e", spot: "#ffffff", mouth: "#b8482a"}
