# Every catalog vehicle with what real carts and UTVs have (issue 31): a roll cage and often a
# roof, a dashboard lip over a recessed footwell, a column shroud, an instrument hump, gauges, a
# console, floors sloped up to 6 deg and from 0.25 to 0.45 m high, kick panels, floor mats, bench,
# bucket or three-cushion seats with sloped cushions and headrests, pedals under the lip and off
# the wheel's line, hanging pedals, curved hoods and fenders (meshes), doors or side nets, brush
# guards, beds wider than the body, open tailgates, and a bag, a bottle or a jacket in the cab.
# Each feature is drawn per scene (models/vehicle_features.h lists them with their ranges;
# `ingress model --scenario scenarios/realistic_sweep.yaml --scene N --figure` draws scene N's
# vehicle). Otherwise as catalog_sweep.yaml: a random pose, clutter, either drive side, a
# walkaround model, the four presets and two random heads, both sensors.
name: realistic_sweep
seed: 31
count: 16
vehicles: [bobcat_4200, cushman_hauler_800, deere_gator_hpx, deere_r_gator, golf_cart,
           honda_big_red, kawasaki_mule_4000, polaris_ranger_ev]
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
# at least 2 mm / 0.2 deg more; rates one more miss over 10 rows or more) at what seed 31's 16
# scenes give now (issue 31; the measured value and its rows in each comment), with two of the
# pedals' own (the share of the pedals a view saw that it found; found pedals on no true pad).
# Measured again with the kick panels, mats, fenders, doors, side nets, brush guards and open
# tailgates drawn: doors hide the floor from the walk and the heads (seat and dashboard found in
# 0.75 and 0.73 of the rows, 0.88 and 0.87 before), and the pedals fare worse
# (docs/measurements.md).
# They hold what is reached, not the issue's targets: the dashboard's face and top in views with
# a footwell or a hump, the pedals and the seat's front in views are short of them
# (docs/measurements.md). Not run by CI (16 scenes, about 7 CPU-minutes; CI runs
# realistic_ci.yaml, four scenes of the same draws):
# `ingress run scenarios/realistic_sweep.yaml --out real` then `ingress gate real`.
gates:
  - {metric: vehicle_found, statistic: rate, sensor: walkaround, min: 0.93}  # 1.000, 16 rows
  - {metric: rect_centre_error_m, statistic: max, sensor: walkaround, max: 0.0545}  # 36.18 mm, 16 rows (21.57 mm before the walkaround's loop was held together: scene 3's rectangle 1.7 deg off on a model whose poses are nearer the truth, docs/measurements.md)
  - {metric: rect_heading_error_deg, statistic: max, sensor: walkaround, max: 1.85}  # 1.07 deg, 16 rows
  - {metric: rect_length_error_m, statistic: max, sensor: walkaround, max: 0.0455}  # 28.82 mm, 16 rows
  - {metric: rect_width_error_m, statistic: max, sensor: walkaround, max: 0.0745}  # 48.32 mm, 16 rows
  - {metric: registered, statistic: rate, sensor: views, min: 0.95}  # 0.964, 192 rows
  - {metric: reg_translation_error_m, statistic: median, sensor: views, max: 0.0075}  # 3.60 mm, 185 rows
  - {metric: reg_translation_error_m, statistic: p95, sensor: views, max: 0.0225}  # 13.36 mm, 185 rows
  - {metric: reg_yaw_error_deg, statistic: median, sensor: views, max: 0.35}  # 0.07 deg, 185 rows
  - {metric: reg_yaw_error_deg, statistic: p95, sensor: views, max: 0.75}  # 0.34 deg, 185 rows
  - {metric: floor_found, statistic: rate, sensor: walkaround, when: floor_visible >= 0.3, min: 0.93}  # 1.000, 15 rows (a cab closed by doors hid the floor of one)
  - {metric: floor_found, statistic: rate, sensor: views, when: floor_visible >= 0.3, min: 0.98}  # 1.000, 83 rows
  - {metric: floor_height_error_m, statistic: median, sensor: any, max: 0.0035}  # 1.15 mm, 144 rows (1.10 mm before the rises by rows of issue 31)
  - {metric: floor_height_error_m, statistic: p95, sensor: any, max: 0.007}  # 4.46 mm, 143 rows (4.30 mm before the cabin fixes of issue 31)
  - {metric: floor_beyond_m, statistic: p95, sensor: any, max: 0.007}  # 4.62 mm, 144 rows (3.89 mm before the rises by rows of issue 31)
  - {metric: wheel_found, statistic: rate, sensor: walkaround, min: 0.93}  # 1.000, 16 rows
  - {metric: wheel_found, statistic: rate, sensor: views, when: rim_visible >= 0.5, min: 0.85}  # 0.867, 105 rows (0.905 before the walkaround's loop was held together: scene 15's model took the passenger's grab bar for its wheel and its views lost theirs; a false wheel to fix, docs/measurements.md)
  - {metric: wheel_found, statistic: max, sensor: views, when: rim_visible <= 0, max: 0}  # 0, 22 rows
  - {metric: wheel_centre_error_m, statistic: median, sensor: any, max: 0.01}  # 5.01 mm, 113 rows
  - {metric: wheel_centre_error_m, statistic: p95, sensor: any, max: 0.027}  # 16.37 mm, 113 rows
  - {metric: wheel_diameter_error_m, statistic: median, sensor: any, max: 0.005}  # 1.72 mm, 113 rows
  - {metric: wheel_diameter_error_m, statistic: p95, sensor: any, max: 0.0155}  # 8.79 mm, 113 rows
  - {metric: wheel_tilt_error_deg, statistic: median, sensor: any, max: 0.45}  # 0.16 deg, 113 rows
  - {metric: wheel_tilt_error_deg, statistic: p95, sensor: any, max: 1.5}  # 0.85 deg, 113 rows
  - {metric: seat_found, statistic: rate, sensor: any, when: front_resolved >= 1, min: 0.84}  # 0.851, 201 rows (0.786 before the rises by rows of issue 31)
  - {metric: seat_front_error_m, statistic: median, sensor: any, max: 0.019}  # 12.49 mm, 171 rows (15.71 mm before the rises by rows of issue 31)
  - {metric: seat_front_error_m, statistic: p95, sensor: any, max: 0.08}  # 53.17 mm, 171 rows (61.91 mm before the rises by rows of issue 31)
  - {metric: seat_height_error_m, statistic: median, sensor: any, max: 0.003}  # 0.96 mm, 171 rows (0.95 mm before the rises by rows of issue 31)
  - {metric: seat_height_error_m, statistic: p95, sensor: any, max: 0.0055}  # 3.77 mm, 171 rows (3.64 mm before the rises by rows of issue 31)
  - {metric: dash_found, statistic: rate, sensor: any, when: front_resolved >= 1, min: 0.66}  # 0.667, 201 rows (0.547 before the rises by rows of issue 31)
  - {metric: dash_rear_error_m, statistic: median, sensor: any, max: 0.029}  # 19.31 mm, 134 rows (22.20 mm before the rises by rows of issue 31)
  - {metric: dash_rear_error_m, statistic: p95, sensor: any, max: 0.074}  # 49.20 mm, 134 rows (81.70 mm before the rises by rows of issue 31)
  - {metric: dash_top_error_m, statistic: median, sensor: any, max: 0.0035}  # 1.49 mm, 134 rows (1.40 mm before the rises by rows of issue 31)
  - {metric: dash_top_error_m, statistic: p95, sensor: any, max: 0.0295}  # 19.51 mm, 134 rows (20.50 mm before the rises by rows of issue 31)
  - {metric: pedals_found_share, statistic: mean, sensor: walkaround, min: 0.62}  # 0.688, 16 rows (0.625 before the pedals stood out of the surfaces around them, issue 31)
  - {metric: pedals_found_share, statistic: mean, sensor: views, min: 0.22}  # 0.233, 185 rows (0.194 before the pedals stood out of the surfaces around them, issue 31)
  - {metric: visible_pedals_found_share, statistic: mean, sensor: views, min: 0.71}  # 0.717, 69 rows (0.727 before pads at the lateral reach were measured whole)
  - {metric: pedals_false, statistic: mean, sensor: any, max: 0.299}  # 0.224, 201 rows (0.199 before pads at the lateral reach were measured whole)
  - {metric: pedal_centre_error_m, statistic: median, sensor: any, max: 0.0505}  # 38.49 mm, 75 rows (33.64 mm before pads at the lateral reach were measured whole)
  - {metric: pedal_centre_error_m, statistic: p95, sensor: any, max: 0.2625}  # 174.95 mm, 75 rows (179.40 mm before pads at the lateral reach were measured whole)
  - {metric: front_resolved, statistic: rate, sensor: walkaround, min: 0.93}  # 1.000, 16 rows
  - {metric: front_resolved, statistic: rate, sensor: views, min: 0.99}  # 1.000, 185 rows
  - {metric: front_correct, statistic: rate, sensor: walkaround, min: 0.93}  # 1.000, 16 rows
  - {metric: front_correct, statistic: rate, sensor: views, min: 0.99}  # 1.000, 185 rows
  - {metric: driver_side_resolved, statistic: rate, sensor: views, when: rim_visible >= 0.5, min: 0.85}  # 0.867, 105 rows (0.905 before: scene 15's false wheel, as above)
  - {metric: driver_side_correct, statistic: rate, sensor: any, min: 0.99}  # 1.000, 113 rows
