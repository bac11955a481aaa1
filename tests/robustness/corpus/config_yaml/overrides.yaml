floor:
  z_min: 0.15
  z_max: 0.40
wheel:
  particles: 200
