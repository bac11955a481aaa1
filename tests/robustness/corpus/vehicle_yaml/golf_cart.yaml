# Golf cart: the roofless two-seat cart the paper tested on (Rasmussen et al. 2013, Fig. 1).
# Units: m, mm, in, ft for lengths; deg for angles. Each figure has a
# published 'source' or is 'estimated' with its basis (../shared/specs/vehicles.md).
name: golf_cart
display_name: Two-seat golf cart, no roof (Club Car Tempo class)
drive: left
roll_bar: false
figures:
  length: {value: 91.5, unit: in, source: "specs/vehicles.md golf cart row (visualfoodie.com, rickshawsprice.com, rmigolfcarts.com; low quality): about 91.5 in"}
  width: {value: 47.25, unit: in, source: "specs/vehicles.md golf cart row (visualfoodie.com, rickshawsprice.com, rmigolfcarts.com; low quality): about 47.25 in"}
  height: {value: 1.26, unit: m, source: "specs/vehicles.md golf cart row (visualfoodie.com, rickshawsprice.com, rmigolfcarts.com; low quality): height to the top of the steering wheel about 1.26 m"}
  wheelbase: {value: 65.5, unit: in, source: "specs/vehicles.md golf cart row (visualfoodie.com, rickshawsprice.com, rmigolfcarts.com; low quality): about 65.5 in"}
  track: {value: 0.88, unit: m, estimated: "golf carts: about 0.88 m front track (vehicle width less tyre width and body overhang)"}
  tyre_diameter: {value: 18, unit: in, source: "specs/vehicles.md golf cart row (visualfoodie.com, rickshawsprice.com, rmigolfcarts.com; low quality): stock tyre 18 x 8.50-8"}
  tyre_width: {value: 8.5, unit: in, source: "specs/vehicles.md golf cart row (visualfoodie.com, rickshawsprice.com, rmigolfcarts.com; low quality): stock tyre 18 x 8.50-8"}
  ground_clearance: {value: 4.5, unit: in, source: "specs/vehicles.md golf cart row (visualfoodie.com, rickshawsprice.com, rmigolfcarts.com; low quality): about 4.5 in"}
  floor_height: {value: 0.28, unit: m, estimated: "ground clearance 0.11 m plus a 0.17 m floor pan; inside the paper's 0.15-0.40 m"}
  floor_length: {value: 0.45, unit: m, estimated: "golf cart footwell, dash to seat front, about 0.45 m"}
  floor_width: {value: 1.0, unit: m, estimated: "interior width: vehicle width less 0.1 m each side"}
  seat_height: {value: 0.62, unit: m, estimated: "cushion 0.34 m above the floor (class range 0.25-0.40 m)"}
  seat_depth: {value: 0.45, unit: m, estimated: "bench cushion depth about 0.45 m"}
  seat_width: {value: 1.05, unit: m, estimated: "two-person bench, about 1.05 m"}
  seat_back_height: {value: 0.4, unit: m, estimated: "seat back about 0.40 m above the cushion"}
  seat_back_angle: {value: 15, unit: deg, estimated: "typical bench recline, 10-20 deg"}
  dashboard_height: {value: 0.8, unit: m, estimated: "golf cart dash top about 0.8 m"}
  dashboard_depth: {value: 0.25, unit: m, estimated: "dash panel about 0.25 m deep"}
  hood_length: {value: 0.45, unit: m, estimated: "front cowl about 0.45 m long"}
  hood_height: {value: 0.7, unit: m, estimated: "front cowl top about 0.7 m"}
  steering_wheel_diameter: {value: 0.346, unit: m, source: "paper, Section IV-B: hand-measured 0.346 m on the test cart"}
  steering_wheel_tilt: {value: 50, unit: deg, estimated: "golf cart columns are steep; inside the paper's 20-70 deg"}
  steering_wheel_tube_radius: {value: 0.014, unit: m, estimated: "rim grip about 28 mm thick"}
  steering_spokes: {value: 3, unit: count, estimated: "three-spoke wheel, common on golf carts"}
  steering_wheel_height: {value: 1.11, unit: m, estimated: "from the published 1.26 m top of the wheel: 1.26 - r sin(tilt) - tube"}
  steering_wheel_setback: {value: 0.25, unit: m, estimated: "wheel centre about 0.25 m behind the dash face"}
  steering_wheel_offset: {value: 0.25, unit: m, estimated: "in front of the driver's half of the bench"}
  steering_column_radius: {value: 0.02, unit: m, estimated: "column about 40 mm across"}
  pedal_count: {value: 2, unit: count, estimated: "accelerator and brake"}
  pedal_width: {value: 0.08, unit: m, estimated: "pedal pad about 80 mm wide"}
  pedal_height: {value: 0.12, unit: m, estimated: "pedal pad top about 0.12 m above the floor"}
  pedal_setback: {value: 0.08, unit: m, estimated: "pedals about 80 mm behind the dash face"}
  pedal_spacing: {value: 0.16, unit: m, estimated: "pedal centres about 0.16 m apart"}
  bed_length: {value: 0.45, unit: m, estimated: "rear bag well about 0.45 m long"}
  bed_width: {value: 0.9, unit: m, estimated: "bag well about 0.9 m wide"}
  bed_height: {value: 0.6, unit: m, estimated: "bag well floor about 0.6 m up"}
  bed_wall_height: {value: 0.1, unit: m, estimated: "low rim around the bag well"}
  roll_bar_height: {value: 1.75, unit: m, estimated: "canopy supports of carts with a roof reach about 1.75 m (unused: no roll bar)"}
