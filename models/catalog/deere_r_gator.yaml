# Deere R-Gator, the robotic M-Gator, one of the paper's seven UTVs.
# Units: m, mm, in, ft for lengths; deg for angles. Each figure has a
# published 'source' or is 'estimated' with its basis (../shared/specs/vehicles.md).
name: deere_r_gator
display_name: Deere R-Gator (M-Gator base)
drive: left
roll_bar: false
figures:
  length: {value: 2.74, unit: m, source: "nbcnews.com id 6331792; strategypage.com 2004-02-25; National Defense Military Units Experiment with Ultralight Vehicles: 'nine-foot-long', about 2.74 m"}
  width: {value: 1.52, unit: m, source: "nbcnews.com id 6331792; strategypage.com 2004-02-25; National Defense Military Units Experiment with Ultralight Vehicles: 'five feet wide', about 1.52 m"}
  height: {value: 0.91, unit: m, source: "nbcnews.com id 6331792; strategypage.com 2004-02-25; National Defense Military Units Experiment with Ultralight Vehicles: about 0.91 m without windshield (M-Gator)"}
  wheelbase: {value: 79, unit: in, source: "nbcnews.com id 6331792; strategypage.com 2004-02-25; National Defense Military Units Experiment with Ultralight Vehicles: 79 in (M-Gator)"}
  track: {value: 48, unit: in, source: "nbcnews.com id 6331792; strategypage.com 2004-02-25; National Defense Military Units Experiment with Ultralight Vehicles: 48 in (M-Gator)"}
  tyre_diameter: {value: 25, unit: in, estimated: "UTV class 22-26 in (specs/vehicles.md)"}
  tyre_width: {value: 0.254, unit: m, estimated: "typical UTV tyre width 10 in (25x10-12 class); no published figure"}
  ground_clearance: {value: 10, unit: in, source: "nbcnews.com id 6331792; strategypage.com 2004-02-25; National Defense Military Units Experiment with Ultralight Vehicles: about 10 in (M-Gator)"}
  floor_height: {value: 0.36, unit: m, estimated: "ground clearance 0.254 m plus floor pan"}
  floor_length: {value: 0.45, unit: m, estimated: "dashboard-to-seat footwell of a two-seat UTV, about 0.45 m"}
  floor_width: {value: 1.28, unit: m, estimated: "interior width: vehicle width less 0.12 m each side"}
  seat_height: {value: 0.62, unit: m, estimated: "low seat to fit the published 0.91 m height; 0.26 m above the floor"}
  seat_depth: {value: 0.48, unit: m, estimated: "bench cushion depth of two-seat UTVs, about 0.45-0.50 m"}
  seat_width: {value: 1.25, unit: m, estimated: "two-person bench about 1.25 m"}
  seat_back_height: {value: 0.28, unit: m, estimated: "low seat back under the published 0.91 m height"}
  seat_back_angle: {value: 15, unit: deg, estimated: "typical bench seat recline, 10-20 deg"}
  dashboard_height: {value: 0.75, unit: m, estimated: "low dash under the published 0.91 m height"}
  dashboard_depth: {value: 0.28, unit: m, estimated: "dash panel depth, about 0.25-0.30 m"}
  hood_length: {value: 0.5, unit: m, estimated: "UTV hood about 0.5 m"}
  hood_height: {value: 0.7, unit: m, estimated: "low hood under the published 0.91 m height"}
  steering_wheel_diameter: {value: 0.35, unit: m, estimated: "small end of the steering wheel class range 0.32-0.43 m (specs/vehicles.md)"}
  steering_wheel_tilt: {value: 35, unit: deg, estimated: "shallow column to keep the wheel under 0.91 m; inside 20-70 deg"}
  steering_wheel_tube_radius: {value: 0.015, unit: m, estimated: "rim grip about 30 mm thick"}
  steering_spokes: {value: 3, unit: count, estimated: "three-spoke wheels are the most common on UTVs"}
  steering_wheel_height: {value: 0.78, unit: m, estimated: "wheel centre under the published 0.91 m height"}
  steering_wheel_setback: {value: 0.25, unit: m, estimated: "wheel centre about 0.25 m behind the dash face"}
  steering_wheel_offset: {value: 0.32, unit: m, estimated: "in front of the driver's half of the bench"}
  steering_column_radius: {value: 0.02, unit: m, estimated: "column shroud about 40 mm across"}
  pedal_count: {value: 2, unit: count, estimated: "accelerator and brake"}
  pedal_width: {value: 0.08, unit: m, estimated: "pedal pad about 80 mm wide"}
  pedal_height: {value: 0.12, unit: m, estimated: "pedal pad top about 0.12 m above the floor"}
  pedal_setback: {value: 0.08, unit: m, estimated: "pedals about 80 mm behind the dash face"}
  pedal_spacing: {value: 0.16, unit: m, estimated: "pedal centres about 0.16 m apart"}
  bed_length: {value: 1.0, unit: m, estimated: "rear bed filling the remaining length"}
  bed_width: {value: 1.3, unit: m, estimated: "bed about 1.3 m wide"}
  bed_height: {value: 0.6, unit: m, estimated: "bed floor about 0.6 m up"}
  bed_wall_height: {value: 0.25, unit: m, estimated: "bed walls about 0.25 m"}
  roll_bar_height: {value: 1.8, unit: m, estimated: "ROPS height of the class (unused: no roll bar)"}
