# Honda Big Red MUV700 (2009), one of the paper's seven UTVs. Modelled with its cage as a roll bar.
# Units: m, mm, in, ft for lengths; deg for angles. Each figure has a
# published 'source' or is 'estimated' with its basis (../shared/specs/vehicles.md).
name: honda_big_red
display_name: Honda Big Red MUV700 (2009)
drive: left
roll_bar: true
figures:
  length: {value: 2913, unit: mm, source: "response.jp 2008/11/05; grainews.ca Honda enters MUV market; 4wheeldirt.com 2009 Big Red: 2913 mm"}
  width: {value: 1626, unit: mm, source: "response.jp 2008/11/05; grainews.ca Honda enters MUV market; 4wheeldirt.com 2009 Big Red: 1626 mm"}
  height: {value: 1.3, unit: m, estimated: "top of seat back and steering wheel without the cage, about 1.3 m"}
  wheelbase: {value: 1923, unit: mm, source: "response.jp 2008/11/05; grainews.ca Honda enters MUV market; 4wheeldirt.com 2009 Big Red: 1923 mm"}
  track: {value: 1.3, unit: m, estimated: "width less tyre width and fender overhang"}
  tyre_diameter: {value: 25, unit: in, estimated: "UTV class 22-26 in (specs/vehicles.md)"}
  tyre_width: {value: 0.254, unit: m, estimated: "typical UTV tyre width 10 in (25x10-12 class); no published figure"}
  ground_clearance: {value: 262, unit: mm, source: "response.jp 2008/11/05; grainews.ca Honda enters MUV market; 4wheeldirt.com 2009 Big Red: 262 mm"}
  floor_height: {value: 0.4, unit: m, estimated: "high ground clearance 0.262 m plus floor pan; the paper's upper bound"}
  floor_length: {value: 0.45, unit: m, estimated: "dashboard-to-seat footwell of a two-seat UTV, about 0.45 m"}
  floor_width: {value: 1.35, unit: m, estimated: "interior width: vehicle width less about 0.14 m each side"}
  seat_height: {value: 0.74, unit: m, estimated: "cushion 0.34 m above the floor (class range 0.25-0.40 m)"}
  seat_depth: {value: 0.48, unit: m, estimated: "bench cushion depth of two-seat UTVs, about 0.45-0.50 m"}
  seat_width: {value: 1.3, unit: m, estimated: "two-person bench about 1.3 m"}
  seat_back_height: {value: 0.45, unit: m, estimated: "seat back about 0.45 m above the cushion"}
  seat_back_angle: {value: 15, unit: deg, estimated: "typical bench seat recline, 10-20 deg"}
  dashboard_height: {value: 0.98, unit: m, estimated: "UTV dash top about 0.98 m"}
  dashboard_depth: {value: 0.28, unit: m, estimated: "dash panel depth, about 0.25-0.30 m"}
  hood_length: {value: 0.55, unit: m, estimated: "UTV hood about 0.55 m"}
  hood_height: {value: 0.88, unit: m, estimated: "hood top about 0.88 m"}
  steering_wheel_diameter: {value: 0.35, unit: m, estimated: "small end of the steering wheel class range 0.32-0.43 m (specs/vehicles.md)"}
  steering_wheel_tilt: {value: 55, unit: deg, estimated: "UTV column angle; inside the paper's 20-70 deg"}
  steering_wheel_tube_radius: {value: 0.015, unit: m, estimated: "rim grip about 30 mm thick"}
  steering_spokes: {value: 3, unit: count, estimated: "three-spoke wheels are the most common on UTVs"}
  steering_wheel_height: {value: 1.1, unit: m, estimated: "wheel centre about 0.36 m above the cushion"}
  steering_wheel_setback: {value: 0.25, unit: m, estimated: "wheel centre about 0.25 m behind the dash face"}
  steering_wheel_offset: {value: 0.34, unit: m, estimated: "in front of the driver's half of the bench"}
  steering_column_radius: {value: 0.02, unit: m, estimated: "column shroud about 40 mm across"}
  pedal_count: {value: 2, unit: count, estimated: "accelerator and brake"}
  pedal_width: {value: 0.08, unit: m, estimated: "pedal pad about 80 mm wide"}
  pedal_height: {value: 0.12, unit: m, estimated: "pedal pad top about 0.12 m above the floor"}
  pedal_setback: {value: 0.08, unit: m, estimated: "pedals about 80 mm behind the dash face"}
  pedal_spacing: {value: 0.16, unit: m, estimated: "pedal centres about 0.16 m apart"}
  bed_length: {value: 33, unit: in, source: "response.jp 2008/11/05; grainews.ca Honda enters MUV market; 4wheeldirt.com 2009 Big Red: bed 33 x 52.6 in"}
  bed_width: {value: 52.6, unit: in, source: "response.jp 2008/11/05; grainews.ca Honda enters MUV market; 4wheeldirt.com 2009 Big Red: bed 33 x 52.6 in"}
  bed_height: {value: 0.82, unit: m, estimated: "bed floor about 0.82 m up"}
  bed_wall_height: {value: 0.28, unit: m, estimated: "about 11 in walls, as the Ranger's"}
  roll_bar_height: {value: 1653, unit: mm, source: "response.jp 2008/11/05; grainews.ca Honda enters MUV market; 4wheeldirt.com 2009 Big Red: height 1653 mm with cage and roof"}
