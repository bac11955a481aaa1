# The paper's experiment (Rasmussen et al. 2013, Sections II-IV): the roofless golf cart, a
# walkaround model fused from a handheld Xtion, and the four static views PassengerMid,
# PassengerRear, DriverSteering and PassengerSteering, each with the Xtion and the tilting Hokuyo.
# The default scenario of `tools/run demo`.
#
# This file is also the commented reference of the scenario format: every key is shown with its
# default, and every key may be left out. Unknown keys and bad values are errors naming the file,
# the line and the key. Lengths are metres, angles degrees.

name: paper_golf_cart
seed: 1          # every random draw of every scene derives from (seed, scene index)
count: 1         # scenes

# Catalog names (`ingress vehicles`), "random" (a catalog vehicle drawn per scene), or vehicle
# .yaml files relative to this file. Scene i takes entry i mod the list's length.
vehicles: [golf_cart]
drive: catalog   # catalog (as the spec says), left, right or random (per scene)
jitter: 0.0      # each spec dimension scaled by a factor in [1 - jitter, 1 + jitter], <= 0.2
# After the jitter, per scene: catalog figures drawn anew, FIGURE: [min, max] (an angle's key
# ends in _deg), and what real vehicles have beyond the template (models/vehicle_features.h lists
# every option and its range): a flag's probability (roof: 0.5), a value's range (lip_depth:
# [0.04, 0.15]), or either with its probability (hump_radius: {p: 0.3, range: [0.12, 0.22]}).
# Options whose parent is off are dropped (no roof without the cage); a draw that makes no valid
# vehicle is drawn again. scenarios/realistic_sweep.yaml draws them all. None by default:
# figures: {floor_height: [0.25, 0.45], steering_wheel_tilt_deg: [20, 60]}
# features: {cage: 0.7, cage_height: [1.75, 2.05], roof: 0.6, lip_depth: {p: 0.7, range: [0.04, 0.15]}}

# Where the vehicle frame stands in the world: a number, or [min, max] drawn per scene.
pose:
  x: 0
  y: 0
  yaw_deg: 0

ground:
  kind: flat       # flat, tilted (a slope, see scenarios/scene_run.h) or rough (low bumps)
  # tilt_deg: [2, 5]   # tilted: the slope drawn per scene, toward a random direction, <= 15
  # bumps: 150         # rough: how many low boxes around the vehicle
  # bump_height: 0.03  # rough: the tallest, m
  # bump_size: 0.25    # rough: the widest, m
  # bump_radius: 4.0   # rough: how far from the vehicle's centre, m

clutter:
  count: 0         # objects around the vehicle: a number or [min, max]
  kinds: [box, barrel, wall, person, vehicle_block]

walkaround:
  frames: 100      # Xtion frames fused into the model every view registers to (>= 10)

sensors: [xtion, hokuyo]

views:
  presets: [PassengerMid, PassengerRear, DriverSteering, PassengerSteering]  # or "all", or []
  random: 0              # extra heads placed around the vehicle per scene, looking at its floor
  standoff: [0.5, 1.2]   # random: from the footprint's edge, m
  height: [1.1, 1.5]     # random: the head above the ground, m

# The error of the head pose the robot reports for rough rectification (kinematics and IMU).
head_error:
  height_sigma: 0.02     # m
  tilt_sigma_deg: 0.5

# Perception configuration overrides, as `--set KEY=VALUE` takes them (`ingress config keys`).
perception: {}

# The simulated sensors' and the walkaround's settings, nested by group (`ingress config keys`
# lists them, `ingress config dump --sensors` shows their defaults; `--set xtion.sunlight=true` on
# the command line comes after these). E.g. {xtion: {sunlight: true}, hokuyo: {range_sigma: 0.02}}.
simulation: {}

# Accuracy gates checked by `ingress gate DIR` on a batch of this scenario (scenarios/gates.h):
# metric (a column of metrics.csv), statistic (median, p95, max, mean, rate), sensor (walkaround,
# xtion, hokuyo, views, any), an optional condition `when: METRIC >= VALUE`, and max or min.
# This scenario's own gates (the demo checks them; CTest's scenarios/paper_golf_cart_gates too).
# Every part the harness grades has gates: the vehicle rectangle, registration, floor,
# steering wheel, seat, dashboard, pedals, front/back and driver side. Each is set at the value
# this scenario gives now (in each comment: the measured value and the rows it is over) with a
# stated margin, so that a change that makes any part worse fails:
#   errors: 1.5 times the measured value, and at least 2 mm (0.2 deg) more, rounded up to 0.5 mm
#           (0.05 deg); medians and, over 30 rows or more, the 95th percentile, else the maximum;
#   rates and mean shares: one more miss than measured over 10 rows or more (rate - 1/rows,
#           rounded down to 0.01), none over fewer; no wheel where no rim point was seen.
gates:
  # The vehicle rectangle (the model)
  - {metric: vehicle_found, statistic: rate, sensor: walkaround, min: 1}  # 1.000, 1 rows
  - {metric: rect_centre_error_m, statistic: max, sensor: walkaround, max: 0.016}  # 10.61 mm, 1 rows
  - {metric: rect_heading_error_deg, statistic: max, sensor: walkaround, max: 0.3}  # 0.06 deg, 1 rows
  - {metric: rect_length_error_m, statistic: max, sensor: walkaround, max: 0.014}  # 7.90 mm, 1 rows (issue 31: wider vehicle bounds)
  - {metric: rect_width_error_m, statistic: max, sensor: walkaround, max: 0.033}  # 21.86 mm, 1 rows
  # Registration (views)
  - {metric: registered, statistic: rate, sensor: views, min: 1}  # 1.000, 8 rows
  - {metric: reg_translation_error_m, statistic: median, sensor: views, max: 0.005}  # 2.69 mm, 8 rows
  - {metric: reg_translation_error_m, statistic: max, sensor: views, max: 0.007}  # 4.64 mm, 8 rows
  - {metric: reg_yaw_error_deg, statistic: median, sensor: views, max: 0.25}  # 0.04 deg, 8 rows
  - {metric: reg_yaw_error_deg, statistic: max, sensor: views, max: 0.35}  # 0.12 deg, 8 rows
  # Floor: found where 30 % of it is visible, height, reach past the true floor
  - {metric: floor_found, statistic: rate, sensor: walkaround, min: 1}  # 1.000, 1 rows
  - {metric: floor_found, statistic: rate, sensor: views, when: floor_visible >= 0.3, min: 1}  # 1.000, 6 rows
  - {metric: floor_height_error_m, statistic: median, sensor: any, max: 0.003}  # 0.54 mm, 8 rows
  - {metric: floor_height_error_m, statistic: max, sensor: any, max: 0.0035}  # 1.06 mm, 8 rows
  - {metric: floor_beyond_m, statistic: max, sensor: any, max: 0.0115}  # 6.23 mm, 8 rows (issue 31: wider vehicle bounds)
  # Steering wheel: found where half the rim is visible, none where none is; centre, diameter, tilt
  - {metric: wheel_found, statistic: rate, sensor: walkaround, min: 1}  # 1.000, 1 rows
  - {metric: wheel_found, statistic: rate, sensor: views, when: rim_visible >= 0.5, min: 1}  # 1.000, 6 rows
  - {metric: wheel_found, statistic: max, sensor: views, when: rim_visible <= 0, max: 0}  # 0, 1 rows
  - {metric: wheel_centre_error_m, statistic: median, sensor: any, max: 0.0045}  # 2.46 mm, 7 rows
  - {metric: wheel_centre_error_m, statistic: max, sensor: any, max: 0.012}  # 7.89 mm, 7 rows
  - {metric: wheel_diameter_error_m, statistic: median, sensor: any, max: 0.0025}  # 0.48 mm, 7 rows
  - {metric: wheel_diameter_error_m, statistic: max, sensor: any, max: 0.005}  # 2.97 mm, 7 rows
  - {metric: wheel_tilt_error_deg, statistic: median, sensor: any, max: 0.4}  # 0.16 deg, 7 rows
  - {metric: wheel_tilt_error_deg, statistic: max, sensor: any, max: 0.45}  # 0.23 deg, 7 rows
  # Seat: found where front/back is resolved; front edge, height
  - {metric: seat_found, statistic: rate, sensor: any, when: front_resolved >= 1, min: 0.88}  # 0.889, 9 rows
  - {metric: seat_front_error_m, statistic: median, sensor: any, max: 0.0285}  # 18.75 mm, 8 rows
  - {metric: seat_front_error_m, statistic: max, sensor: any, max: 0.0885}  # 58.75 mm, 8 rows
  - {metric: seat_height_error_m, statistic: median, sensor: any, max: 0.003}  # 0.88 mm, 8 rows
  - {metric: seat_height_error_m, statistic: max, sensor: any, max: 0.0045}  # 2.33 mm, 8 rows
  # Dashboard: found where front/back is resolved; face, top
  - {metric: dash_found, statistic: rate, sensor: any, when: front_resolved >= 1, min: 1}  # 1.000, 9 rows (0.889 before the rises by rows of issue 31)
  - {metric: dash_rear_error_m, statistic: median, sensor: any, max: 0.0295}  # 19.54 mm, 9 rows (11.25 mm before the walkaround's loop was held together: the dashboard face measured in the rectangle's frame)
  - {metric: dash_rear_error_m, statistic: max, sensor: any, max: 0.047}  # 31.25 mm, 8 rows
  - {metric: dash_top_error_m, statistic: median, sensor: any, max: 0.003}  # 0.70 mm, 9 rows (0.71 mm before the rises by rows of issue 31)
  - {metric: dash_top_error_m, statistic: max, sensor: any, max: 0.0045}  # 2.37 mm, 8 rows
  # Pedals: the share of true pedals found (a centre within 5 cm), centre error
  - {metric: pedals_found_share, statistic: mean, sensor: walkaround, min: 1}  # 1.000, 1 rows
  - {metric: pedals_found_share, statistic: mean, sensor: views, min: 0.625}  # 0.625, 8 rows (0.500 before the pedals stood out of the surfaces around them, issue 31)
  - {metric: pedal_centre_error_m, statistic: median, sensor: any, max: 0.0275}  # 18.08 mm, 7 rows (18.19 mm before the pedals stood out of the surfaces around them, issue 31)
  - {metric: pedal_centre_error_m, statistic: max, sensor: any, max: 0.108}  # 71.98 mm, 6 rows
  # Front/back and driver side: resolved and correct
  - {metric: front_resolved, statistic: rate, sensor: walkaround, min: 1}  # 1.000, 1 rows
  - {metric: front_resolved, statistic: rate, sensor: views, min: 1}  # 1.000, 8 rows
  - {metric: front_correct, statistic: rate, sensor: walkaround, min: 1}  # 1.000, 1 rows
  - {metric: front_correct, statistic: rate, sensor: views, min: 1}  # 1.000, 8 rows
  - {metric: driver_side_resolved, statistic: rate, sensor: views, when: rim_visible >= 0.5, min: 1}  # 1.000, 6 rows
  - {metric: driver_side_correct, statistic: rate, sensor: any, min: 1}  # 1.000, 7 rows
