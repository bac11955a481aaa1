# Kawasaki Mule 4000, one of the paper's seven UTVs; most figures from its sibling, the Mule 4010.
# Units: m, mm, in, ft for lengths; deg for angles. Each figure has a
# published 'source' or is 'estimated' with its basis (../shared/specs/vehicles.md).
name: kawasaki_mule_4000
display_name: Kawasaki Mule 4000
drive: left
roll_bar: false
figures:
  length: {value: 3.0, unit: m, source: "fwi.co.uk Mule 4010 test; farmtrader.co.nz review 1111; lafranceagricole.fr: about 3.0 m (sibling Mule 4010)"}
  width: {value: 1.52, unit: m, estimated: "the published 'just under 2 m' for the 4010 is doubtful; UTV class 1.4-1.65 m"}
  height: {value: 1.3, unit: m, estimated: "top of seat back and steering wheel without the cage, about 1.3 m"}
  wheelbase: {value: 2.0, unit: m, estimated: "UTV class 1.8-2.1 m (specs/vehicles.md)"}
  track: {value: 1.2, unit: m, estimated: "width less tyre width and fender overhang"}
  tyre_diameter: {value: 24, unit: in, estimated: "UTV class 22-26 in (specs/vehicles.md)"}
  tyre_width: {value: 0.254, unit: m, estimated: "typical UTV tyre width 10 in (25x10-12 class); no published figure"}
  ground_clearance: {value: 0.19, unit: m, source: "fwi.co.uk Mule 4010 test; farmtrader.co.nz review 1111; lafranceagricole.fr: 0.175 to 0.20 m (Mule 4010); mid value"}
  floor_height: {value: 0.33, unit: m, estimated: "ground clearance 0.19 m plus floor pan"}
  floor_length: {value: 0.45, unit: m, estimated: "dashboard-to-seat footwell of a two-seat UTV, about 0.45 m"}
  floor_width: {value: 1.28, unit: m, estimated: "interior width: vehicle width less 0.12 m each side"}
  seat_height: {value: 0.67, unit: m, estimated: "cushion 0.34 m above the floor (class range 0.25-0.40 m)"}
  seat_depth: {value: 0.48, unit: m, estimated: "bench cushion depth of two-seat UTVs, about 0.45-0.50 m"}
  seat_width: {value: 1.25, unit: m, estimated: "two-person bench about 1.25 m"}
  seat_back_height: {value: 0.45, unit: m, estimated: "seat back about 0.45 m above the cushion"}
  seat_back_angle: {value: 15, unit: deg, estimated: "typical bench seat recline, 10-20 deg"}
  dashboard_height: {value: 0.92, unit: m, estimated: "UTV dash top about 0.92 m"}
  dashboard_depth: {value: 0.28, unit: m, estimated: "dash panel depth, about 0.25-0.30 m"}
  hood_length: {value: 0.5, unit: m, estimated: "UTV hood about 0.5 m"}
  hood_height: {value: 0.85, unit: m, estimated: "hood top about 0.85 m"}
  steering_wheel_diameter: {value: 0.35, unit: m, estimated: "small end of the steering wheel class range 0.32-0.43 m (specs/vehicles.md)"}
  steering_wheel_tilt: {value: 55, unit: deg, estimated: "UTV column angle; inside the paper's 20-70 deg"}
  steering_wheel_tube_radius: {value: 0.015, unit: m, estimated: "rim grip about 30 mm thick"}
  steering_spokes: {value: 3, unit: count, estimated: "three-spoke wheels are the most common on UTVs"}
  steering_wheel_height: {value: 1.04, unit: m, estimated: "wheel centre about 0.37 m above the cushion"}
  steering_wheel_setback: {value: 0.25, unit: m, estimated: "wheel centre about 0.25 m behind the dash face"}
  steering_wheel_offset: {value: 0.32, unit: m, estimated: "in front of the driver's half of the bench"}
  steering_column_radius: {value: 0.02, unit: m, estimated: "column shroud about 40 mm across"}
  pedal_count: {value: 2, unit: count, estimated: "accelerator and brake"}
  pedal_width: {value: 0.08, unit: m, estimated: "pedal pad about 80 mm wide"}
  pedal_height: {value: 0.12, unit: m, estimated: "pedal pad top about 0.12 m above the floor"}
  pedal_setback: {value: 0.08, unit: m, estimated: "pedals about 80 mm behind the dash face"}
  pedal_spacing: {value: 0.16, unit: m, estimated: "pedal centres about 0.16 m apart"}
  bed_length: {value: 1.15, unit: m, source: "fwi.co.uk Mule 4010 test; farmtrader.co.nz review 1111; lafranceagricole.fr: load bay about 0.28 x 1.15 x 1.30 m (Mule 4010); 1.15 taken as the length"}
  bed_width: {value: 1.3, unit: m, source: "fwi.co.uk Mule 4010 test; farmtrader.co.nz review 1111; lafranceagricole.fr: load bay about 0.28 x 1.15 x 1.30 m; 1.30 taken as the width"}
  bed_height: {value: 0.78, unit: m, estimated: "bed floor about 0.78 m up"}
  bed_wall_height: {value: 0.28, unit: m, source: "fwi.co.uk Mule 4010 test; farmtrader.co.nz review 1111; lafranceagricole.fr: load bay about 0.28 x 1.15 x 1.30 m; 0.28 deep"}
  roll_bar_height: {value: 1.9, unit: m, estimated: "ROPS height of the class (unused: no roll bar)"}
