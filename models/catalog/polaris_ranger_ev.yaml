# Polaris Ranger EV (2011), one of the seven UTVs the paper learned its bounds from.
# Units: m, mm, in, ft for lengths; deg for angles. Each figure has a
# published 'source' or is 'estimated' with its basis (../shared/specs/vehicles.md).
name: polaris_ranger_ev
display_name: Polaris Ranger EV (2011)
drive: left
roll_bar: false
figures:
  length: {value: 108, unit: in, source: "4wheeldirt.com 2011 Polaris EV first ride; greenrightnow.com 2009 review: 108 in"}
  width: {value: 56.5, unit: in, source: "4wheeldirt.com 2011 Polaris EV first ride; greenrightnow.com 2009 review: 56.5 in"}
  height: {value: 1.3, unit: m, estimated: "top of seat back and steering wheel without the ROPS cage, about 1.3 m"}
  wheelbase: {value: 72, unit: in, source: "4wheeldirt.com 2011 Polaris EV first ride; greenrightnow.com 2009 review: 72 in"}
  track: {value: 1.15, unit: m, estimated: "width less tyre width and fender overhang"}
  tyre_diameter: {value: 25, unit: in, estimated: "UTV class 22-26 in (specs/vehicles.md)"}
  tyre_width: {value: 0.254, unit: m, estimated: "typical UTV tyre width 10 in (25x10-12 class); no published figure"}
  ground_clearance: {value: 0.25, unit: m, estimated: "UTV class 0.17-0.30 m"}
  floor_height: {value: 0.38, unit: m, estimated: "ground clearance plus a 0.1-0.13 m floor pan; inside the paper's 0.15-0.40 m"}
  floor_length: {value: 0.45, unit: m, estimated: "dashboard-to-seat footwell of a two-seat UTV, about 0.45 m"}
  floor_width: {value: 1.2, unit: m, estimated: "interior width: vehicle width less about 0.12 m of side panels each side"}
  seat_height: {value: 0.72, unit: m, estimated: "cushion 0.34 m above the floor (class range 0.25-0.40 m)"}
  seat_depth: {value: 0.48, unit: m, estimated: "bench cushion depth of two-seat UTVs, about 0.45-0.50 m"}
  seat_width: {value: 1.25, unit: m, estimated: "two-person bench about 1.25 m"}
  seat_back_height: {value: 0.45, unit: m, estimated: "seat back about 0.45 m above the cushion"}
  seat_back_angle: {value: 15, unit: deg, estimated: "typical bench seat recline, 10-20 deg"}
  dashboard_height: {value: 0.95, unit: m, estimated: "UTV dash top about 0.95 m"}
  dashboard_depth: {value: 0.28, unit: m, estimated: "dash panel depth, about 0.25-0.30 m"}
  hood_length: {value: 0.45, unit: m, estimated: "short hood of an electric UTV"}
  hood_height: {value: 0.85, unit: m, estimated: "hood top about 0.85 m"}
  steering_wheel_diameter: {value: 0.35, unit: m, estimated: "small end of the steering wheel class range 0.32-0.43 m (specs/vehicles.md)"}
  steering_wheel_tilt: {value: 55, unit: deg, estimated: "UTV column angle; inside the paper's 20-70 deg"}
  steering_wheel_tube_radius: {value: 0.015, unit: m, estimated: "rim grip about 30 mm thick"}
  steering_spokes: {value: 3, unit: count, estimated: "three-spoke wheels are the most common on UTVs"}
  steering_wheel_height: {value: 1.08, unit: m, estimated: "wheel centre about 0.36 m above the cushion"}
  steering_wheel_setback: {value: 0.25, unit: m, estimated: "wheel centre about 0.25 m behind the dash face"}
  steering_wheel_offset: {value: 0.32, unit: m, estimated: "in front of the driver's half of the bench"}
  steering_column_radius: {value: 0.02, unit: m, estimated: "column shroud about 40 mm across"}
  pedal_count: {value: 2, unit: count, estimated: "accelerator and brake"}
  pedal_width: {value: 0.08, unit: m, estimated: "pedal pad about 80 mm wide"}
  pedal_height: {value: 0.12, unit: m, estimated: "pedal pad top about 0.12 m above the floor"}
  pedal_setback: {value: 0.08, unit: m, estimated: "pedals about 80 mm behind the dash face"}
  pedal_spacing: {value: 0.16, unit: m, estimated: "pedal centres about 0.16 m apart"}
  bed_length: {value: 0.94, unit: m, source: "4wheeldirt.com 2011 Polaris EV first ride; greenrightnow.com 2009 review: bed 51 x 37 x 11 in; 37 in taken as the length"}
  bed_width: {value: 1.295, unit: m, source: "4wheeldirt.com 2011 Polaris EV first ride; greenrightnow.com 2009 review: bed 51 x 37 x 11 in; 51 in taken as the width"}
  bed_height: {value: 0.8, unit: m, estimated: "bed floor about 0.8 m up"}
  bed_wall_height: {value: 0.279, unit: m, source: "4wheeldirt.com 2011 Polaris EV first ride; greenrightnow.com 2009 review: bed 51 x 37 x 11 in; 11 in deep"}
  roll_bar_height: {value: 1.87, unit: m, estimated: "ROPS cage top about 1.87 m (unused: modelled roofless)"}
