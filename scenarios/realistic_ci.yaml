# realistic_sweep.yaml at the size CI affords (issue 31): four scenes (a golf cart, a Gator, a
# Mule, a Big Red) with the same feature draws, gated on every part by `tools/run test`
# (tests/scenarios/gates_scenario_test.cmake). The full sweep's figures are in
# docs/measurements.md.
name: realistic_ci
seed: 31
count: 4
vehicles: [golf_cart, deere_gator_hpx, kawasaki_mule_4000, honda_big_red]
drive: random
jitter: 0.05
# Catalog figures drawn anew per scene, over the class's range rather than the sheets'.
figures:
  floor_height: [0.25, 0.45]
  steering_wheel_diameter: [0.30, 0.38]
  steering_wheel_tilt_deg: [20, 60]
  steering_spokes: [2, 4]
  seat_back_angle_deg: [5, 25]
  pedal_count: [1, 3]
features:
  cage: 0.7
  cage_height: [1.75, 2.05]
  roof: 0.6
  grab_bar: 0.3
  lip_depth: {p: 0.7, range: [0.04, 0.15]}
  column_shroud: 0.5
  hump_radius: {p: 0.3, range: [0.12, 0.22]}
  gauges: {p: 0.5, range: [1, 3]}
  console: 0.3
  floor_slope_deg: {p: 0.6, range: [-6, 6]}
  seat_cushions: [1, 3]
  seat_gap: [0.05, 0.2]
  cushion_rise: {p: 0.6, range: [0.01, 0.06]}
  headrests: 0.4
  pedal_forward: {p: 0.5, range: [0.02, 0.15]}
  pedal_lateral: {p: 0.5, range: [-0.1, 0.2]}
  pedal_arms: 0.4
  curved_hood: 0.6
  bed_overhang: {p: 0.4, range: [0.01, 0.06]}
  bag_on_seat: 0.2
  bottle: 0.2
  jacket: 0.2
  kick_panel: {p: 0.4, range: [0.04, 0.12]}
  floor_mat: {p: 0.4, range: [0.006, 0.015]}
  fenders: 0.5
  doors: 0.25
  side_nets: 0.3
  brush_guard: 0.3
  tailgate_open: 0.2
pose:
  x: [-1, 1]
  y: [-1, 1]
  yaw_deg: [0, 360]
clutter:
  count: [2, 8]
walkaround:
  frames: 100
sensors: [xtion, hokuyo]
views:
  presets: all
  random: 2

# Gates on every part, set by catalog_sweep.yaml's rule (errors 1.5 times the measured value and
# at least 2 mm / 0.2 deg more; rates one more miss over 10 rows or more) at what these four scenes
# give now (the measured value and its rows in each comment), with two of the pedals' own: the
# share of the pedals a view saw that it found, and the found pedals on no true pad. They hold what
# is reached, not issue 31's targets: two of the four cabs have doors (the Gator, the Big Red),
# which hide the floor, so the seat and the dashboard are found in about half the rows; and the
# dashboard's face and top in views with a footwell or a hump, and the seat's front in views, are
# short of them (docs/measurements.md).
gates:
  - {metric: vehicle_found, statistic: rate, sensor: walkaround, min: 1.00}  # 1.000, 4 rows
  - {metric: rect_centre_error_m, statistic: max, sensor: walkaround, max: 0.015}  # 8.60 mm, 4 rows
  - {metric: rect_heading_error_deg, statistic: max, sensor: walkaround, max: 0.6}  # 0.25 deg, 4 rows
  - {metric: rect_length_error_m, statistic: max, sensor: walkaround, max: 0.0135}  # 8.82 mm, 4 rows (1.68 mm before, when the walkaround's loop was held together; the rectangle's refinement stops short on the more accurate model, docs/measurements.md)
  - {metric: rect_width_error_m, statistic: max, sensor: walkaround, max: 0.0405}  # 25.41 mm, 4 rows
  - {metric: registered, statistic: rate, sensor: views, min: 0.91}  # 0.938, 48 rows
  - {metric: reg_translation_error_m, statistic: median, sensor: views, max: 0.0085}  # 4.03 mm, 45 rows
  - {metric: reg_translation_error_m, statistic: p95, sensor: views, max: 0.0245}  # 14.67 mm, 45 rows
  - {metric: reg_yaw_error_deg, statistic: median, sensor: views, max: 0.35}  # 0.09 deg, 45 rows
  - {metric: reg_yaw_error_deg, statistic: p95, sensor: views, max: 0.55}  # 0.23 deg, 45 rows
  - {metric: floor_found, statistic: rate, sensor: walkaround, min: 1.00}  # 1.000, 4 rows
  - {metric: floor_found, statistic: rate, sensor: views, when: floor_visible >= 0.3, min: 0.93}  # 1.000, 16 rows
  - {metric: floor_height_error_m, statistic: median, sensor: any, max: 0.0035}  # 1.05 mm, 26 rows (1.04 mm before the cabin fixes of issue 31)
  - {metric: floor_height_error_m, statistic: p95, sensor: any, max: 0.0075}  # 3.57 mm, 26 rows
  - {metric: floor_beyond_m, statistic: p95, sensor: any, max: 0.0245}  # 14.77 mm, 26 rows
  - {metric: wheel_found, statistic: rate, sensor: walkaround, min: 1.00}  # 1.000, 4 rows
  - {metric: wheel_found, statistic: rate, sensor: views, when: rim_visible >= 0.5, min: 0.81}  # 0.864, 22 rows
  - {metric: wheel_found, statistic: max, sensor: views, when: rim_visible <= 0, max: 0}  # 0, 6 rows
  - {metric: wheel_centre_error_m, statistic: median, sensor: any, max: 0.0085}  # 4.29 mm, 23 rows
  - {metric: wheel_centre_error_m, statistic: p95, sensor: any, max: 0.0165}  # 9.37 mm, 23 rows
  - {metric: wheel_diameter_error_m, statistic: median, sensor: any, max: 0.004}  # 1.15 mm, 23 rows
  - {metric: wheel_diameter_error_m, statistic: p95, sensor: any, max: 0.0115}  # 6.30 mm, 23 rows
  - {metric: wheel_tilt_error_deg, statistic: median, sensor: any, max: 0.55}  # 0.22 deg, 23 rows
  - {metric: wheel_tilt_error_deg, statistic: p95, sensor: any, max: 1.1}  # 0.57 deg, 23 rows
  - {metric: seat_found, statistic: rate, sensor: any, when: front_resolved >= 1, min: 0.64}  # 0.660, 50 rows (0.620 before the rises by rows of issue 31)
  - {metric: seat_front_error_m, statistic: median, sensor: any, max: 0.015}  # 9.85 mm, 33 rows (19.92 mm before the rises by rows of issue 31)
  - {metric: seat_front_error_m, statistic: p95, sensor: any, max: 0.0605}  # 40.08 mm, 33 rows (66.57 mm before the rises by rows of issue 31)
  - {metric: seat_height_error_m, statistic: median, sensor: any, max: 0.003}  # 0.99 mm, 33 rows (1.12 mm before the rises by rows of issue 31)
  - {metric: seat_height_error_m, statistic: p95, sensor: any, max: 0.0055}  # 3.20 mm, 31 rows (148.27 mm before the cabin fixes of issue 31)
  - {metric: dash_found, statistic: rate, sensor: any, when: front_resolved >= 1, min: 0.62}  # 0.640, 50 rows (0.520 before the rises by rows of issue 31)
  - {metric: dash_rear_error_m, statistic: median, sensor: any, max: 0.021}  # 16.02 mm, 32 rows (13.99 mm before the rises by rows of issue 31)
  - {metric: dash_rear_error_m, statistic: p95, sensor: any, max: 0.051}  # 33.99 mm, 32 rows (67.26 mm before the rises by rows of issue 31)
  - {metric: dash_top_error_m, statistic: median, sensor: any, max: 0.0045}  # 2.11 mm, 32 rows (2.43 mm before the rises by rows of issue 31)
  - {metric: dash_top_error_m, statistic: p95, sensor: any, max: 0.029}  # 19.18 mm, 32 rows (12.56 mm before the rises by rows of issue 31)
  - {metric: pedals_found_share, statistic: mean, sensor: walkaround, min: 0.75}  # 0.750, 4 rows
  - {metric: pedals_found_share, statistic: mean, sensor: views, min: 0.21}  # 0.236, 46 rows (0.192 before the pedals stood out of the surfaces around them, issue 31)
  - {metric: visible_pedals_found_share, statistic: mean, sensor: views, min: 0.86}  # 0.933, 15 rows (0.767 before the pedals stood out of the surfaces around them, issue 31)
  - {metric: pedals_false, statistic: mean, sensor: any, max: 0.36}  # 0.280, 50 rows (0.240 before pads at the lateral reach were measured whole)
  - {metric: pedal_centre_error_m, statistic: median, sensor: any, max: 0.0475}  # 35.18 mm, 21 rows (31.66 mm before pads at the lateral reach were measured whole)
  - {metric: pedal_centre_error_m, statistic: p95, sensor: any, max: 0.282}  # 187.92 mm, 21 rows (120.37 mm before pads at the lateral reach were measured whole)
  - {metric: front_resolved, statistic: rate, sensor: walkaround, min: 1.00}  # 1.000, 4 rows
  - {metric: front_resolved, statistic: rate, sensor: views, min: 0.97}  # 1.000, 45 rows
  - {metric: front_correct, statistic: rate, sensor: walkaround, min: 1.00}  # 1.000, 4 rows
  - {metric: front_correct, statistic: rate, sensor: views, min: 0.97}  # 1.000, 45 rows
  - {metric: driver_side_resolved, statistic: rate, sensor: views, when: rim_visible >= 0.5, min: 0.81}  # 0.864, 22 rows
  - {metric: driver_side_correct, statistic: rate, sensor: any, min: 0.95}  # 1.000, 23 rows
