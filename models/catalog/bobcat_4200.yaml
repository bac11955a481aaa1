# Bobcat 4200 4x2, one of the paper's seven UTVs. No published figure was found: every figure is estimated.
# Units: m, mm, in, ft for lengths; deg for angles. Each figure has a
# published 'source' or is 'estimated' with its basis (../shared/specs/vehicles.md).
name: bobcat_4200
display_name: Bobcat 4200 4x2
drive: left
roll_bar: false
figures:
  length: {value: 2.95, unit: m, estimated: "UTV class length 2.7-3.35 m (specs/vehicles.md); no published figure found"}
  width: {value: 1.52, unit: m, estimated: "UTV class width 1.4-1.65 m; no published figure found"}
  height: {value: 1.3, unit: m, estimated: "top of seat back and steering wheel without a cage, about 1.3 m"}
  wheelbase: {value: 1.9, unit: m, estimated: "UTV class wheelbase 1.8-2.1 m"}
  track: {value: 1.2, unit: m, estimated: "width less tyre width and fender overhang"}
  tyre_diameter: {value: 24, unit: in, estimated: "UTV class tyres 22-26 in"}
  tyre_width: {value: 0.254, unit: m, estimated: "typical UTV tyre width 10 in (25x10-12 class); no published figure"}
  ground_clearance: {value: 0.22, unit: m, estimated: "UTV class clearance 0.17-0.30 m"}
  floor_height: {value: 0.36, unit: m, estimated: "ground clearance plus floor pan; inside the paper's 0.15-0.40 m"}
  floor_length: {value: 0.45, unit: m, estimated: "dashboard-to-seat footwell of a two-seat UTV, about 0.45 m"}
  floor_width: {value: 1.28, unit: m, estimated: "interior width: vehicle width less 0.12 m each side"}
  seat_height: {value: 0.7, unit: m, estimated: "cushion 0.34 m above the floor (class range 0.25-0.40 m)"}
  seat_depth: {value: 0.48, unit: m, estimated: "bench cushion depth of two-seat UTVs, about 0.45-0.50 m"}
  seat_width: {value: 1.22, unit: m, estimated: "two-person bench about 1.22 m"}
  seat_back_height: {value: 0.42, unit: m, estimated: "seat back about 0.42 m above the cushion"}
  seat_back_angle: {value: 15, unit: deg, estimated: "typical bench seat recline, 10-20 deg"}
  dashboard_height: {value: 0.93, unit: m, estimated: "UTV dash top about 0.93 m"}
  dashboard_depth: {value: 0.28, unit: m, estimated: "dash panel depth, about 0.25-0.30 m"}
  hood_length: {value: 0.5, unit: m, estimated: "UTV hood about 0.5 m"}
  hood_height: {value: 0.84, unit: m, estimated: "hood top about 0.84 m"}
  steering_wheel_diameter: {value: 0.35, unit: m, estimated: "small end of the steering wheel class range 0.32-0.43 m (specs/vehicles.md)"}
  steering_wheel_tilt: {value: 55, unit: deg, estimated: "UTV column angle; inside the paper's 20-70 deg"}
  steering_wheel_tube_radius: {value: 0.015, unit: m, estimated: "rim grip about 30 mm thick"}
  steering_spokes: {value: 3, unit: count, estimated: "three-spoke wheels are the most common on UTVs"}
  steering_wheel_height: {value: 1.06, unit: m, estimated: "wheel centre about 0.36 m above the cushion"}
  steering_wheel_setback: {value: 0.25, unit: m, estimated: "wheel centre about 0.25 m behind the dash face"}
  steering_wheel_offset: {value: 0.31, unit: m, estimated: "in front of the driver's half of the bench"}
  steering_column_radius: {value: 0.02, unit: m, estimated: "column shroud about 40 mm across"}
  pedal_count: {value: 2, unit: count, estimated: "accelerator and brake"}
  pedal_width: {value: 0.08, unit: m, estimated: "pedal pad about 80 mm wide"}
  pedal_height: {value: 0.12, unit: m, estimated: "pedal pad top about 0.12 m above the floor"}
  pedal_setback: {value: 0.08, unit: m, estimated: "pedals about 80 mm behind the dash face"}
  pedal_spacing: {value: 0.16, unit: m, estimated: "pedal centres about 0.16 m apart"}
  bed_length: {value: 1.05, unit: m, estimated: "rear bed filling the length behind the seat"}
  bed_width: {value: 1.32, unit: m, estimated: "bed about as wide as the vehicle less 0.1 m each side"}
  bed_height: {value: 0.78, unit: m, estimated: "bed floor about 0.78 m up"}
  bed_wall_height: {value: 0.28, unit: m, estimated: "bed walls about 0.28 m, as the Ranger's"}
  roll_bar_height: {value: 1.85, unit: m, estimated: "ROPS height of the class (unused: no roll bar)"}
