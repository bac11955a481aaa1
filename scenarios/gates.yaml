# What CI grades (the CTest test scenarios/gates, label accuracy): four catalog vehicles of
# different sizes at random poses with clutter, jittered specs, either drive side, the paper's
# four views and one random head, both sensors; then `ingress gate` on the batch against the
# gates below. The format's reference is scenarios/paper_golf_cart.yaml.
#
# Every part the harness grades has gates: the vehicle rectangle, registration, floor,
# steering wheel, seat, dashboard, pedals, front/back and driver side. Each is set at the value
# this scenario gives now (in each comment: the measured value and the rows it is over) with a
# stated margin, so that a change that makes any part worse fails:
#   errors: 1.5 times the measured value, and at least 2 mm (0.2 deg) more, rounded up to 0.5 mm
#           (0.05 deg); medians and, over 30 rows or more, the 95th percentile, else the maximum;
#   rates and mean shares: one more miss than measured over 10 rows or more (rate - 1/rows,
#           rounded down to 0.01), none over fewer; no wheel where no rim point was seen.
name: gates
seed: 5
count: 4
vehicles: [golf_cart, kawasaki_mule_4000, polaris_ranger_ev, honda_big_red]
drive: random
jitter: 0.05
pose:
  x: [-1, 1]
  y: [-1, 1]
  yaw_deg: [0, 360]
clutter:
  count: [2, 6]
walkaround:
  frames: 100
sensors: [xtion, hokuyo]
views:
  presets: all
  random: 1

gates:
  # The vehicle rectangle (the model)
  - {metric: vehicle_found, statistic: rate, sensor: walkaround, min: 1}  # 1.000, 4 rows
  - {metric: rect_centre_error_m, statistic: max, sensor: walkaround, max: 0.029}  # 19.18 mm, 4 rows (7.01 mm before, when the walkaround's loop was held together; the rectangle's refinement stops short on the more accurate model, docs/measurements.md)
  - {metric: rect_heading_error_deg, statistic: max, sensor: walkaround, max: 0.35}  # 0.13 deg, 4 rows
  - {metric: rect_length_error_m, statistic: max, sensor: walkaround, max: 0.0635}  # 42.33 mm, 4 rows (9.20 mm before, when the walkaround's loop was held together; the rectangle's refinement stops short on the more accurate model, docs/measurements.md)
  - {metric: rect_width_error_m, statistic: max, sensor: walkaround, max: 0.022}  # 14.38 mm, 4 rows
  # Registration (views)
  - {metric: registered, statistic: rate, sensor: views, min: 0.97}  # 1.000, 40 rows
  - {metric: reg_translation_error_m, statistic: median, sensor: views, max: 0.0055}  # 3.09 mm, 40 rows
  - {metric: reg_translation_error_m, statistic: p95, sensor: views, max: 0.0155}  # 10.08 mm, 40 rows
  - {metric: reg_yaw_error_deg, statistic: median, sensor: views, max: 0.3}  # 0.08 deg, 40 rows
  - {metric: reg_yaw_error_deg, statistic: p95, sensor: views, max: 0.4}  # 0.20 deg, 40 rows
  # Floor: found where 30 % of it is visible, height, reach past the true floor
  - {metric: floor_found, statistic: rate, sensor: walkaround, min: 1}  # 1.000, 4 rows
  - {metric: floor_found, statistic: rate, sensor: views, when: floor_visible >= 0.3, min: 0.96}  # 1.000, 26 rows
  - {metric: floor_height_error_m, statistic: median, sensor: any, max: 0.003}  # 0.95 mm, 42 rows
  - {metric: floor_height_error_m, statistic: p95, sensor: any, max: 0.005}  # 2.75 mm, 42 rows
  - {metric: floor_beyond_m, statistic: p95, sensor: any, max: 0.007}  # 4.49 mm, 42 rows
  # Steering wheel: found where half the rim is visible, none where none is; centre, diameter, tilt
  # (their 95th percentiles where half the rim is visible, as issue 31's targets are: a wheel
  # fitted to 42 % of a rim from a random Xtion head is 2.4 cm and 3.8 deg off)
  - {metric: wheel_found, statistic: rate, sensor: walkaround, min: 1}  # 1.000, 4 rows
  - {metric: wheel_found, statistic: rate, sensor: views, when: rim_visible >= 0.5, min: 0.96}  # 1.000, 26 rows
  - {metric: wheel_found, statistic: max, sensor: views, when: rim_visible <= 0, max: 0}  # 0, 1 rows
  - {metric: wheel_centre_error_m, statistic: median, sensor: any, max: 0.007}  # 4.48 mm, 30 rows
  - {metric: wheel_centre_error_m, statistic: p95, sensor: any, when: rim_visible >= 0.5, max: 0.015}  # 11.3 mm, 29 rows
  - {metric: wheel_diameter_error_m, statistic: median, sensor: any, max: 0.0035}  # 1.13 mm, 30 rows
  - {metric: wheel_diameter_error_m, statistic: p95, sensor: any, when: rim_visible >= 0.5, max: 0.011}  # 7.66 mm, 29 rows
  - {metric: wheel_tilt_error_deg, statistic: median, sensor: any, max: 0.45}  # 0.21 deg, 30 rows
  - {metric: wheel_tilt_error_deg, statistic: p95, sensor: any, when: rim_visible >= 0.5, max: 1.2}  # 1.09 deg, 29 rows
  # Seat: found where front/back is resolved; front edge, height
  - {metric: seat_found, statistic: rate, sensor: any, when: front_resolved >= 1, min: 0.97}  # 1.000, 44 rows (0.977 before the cabin fixes of issue 31)
  - {metric: seat_front_error_m, statistic: median, sensor: any, max: 0.015}  # 10.00 mm, 44 rows (5.26 mm before, the seat front measured in the rectangle's frame, 42 mm long on one model)
  - {metric: seat_front_error_m, statistic: p95, sensor: any, max: 0.0645}  # 42.79 mm, 44 rows (25.26 mm before, as the median)
  - {metric: seat_height_error_m, statistic: median, sensor: any, max: 0.0035}  # 1.12 mm, 44 rows (1.03 mm before the rises by rows of issue 31)
  - {metric: seat_height_error_m, statistic: p95, sensor: any, max: 0.0045}  # 2.53 mm, 44 rows (3.22 mm before the cabin fixes of issue 31)
  # Dashboard: found where front/back is resolved; face, top
  - {metric: dash_found, statistic: rate, sensor: any, when: front_resolved >= 1, min: 0.9}  # 0.932, 44 rows (0.886 before the rises by rows of issue 31)
  - {metric: dash_rear_error_m, statistic: median, sensor: any, max: 0.032}  # 21.08 mm, 42 rows
  - {metric: dash_rear_error_m, statistic: p95, sensor: any, max: 0.11}  # 73.20 mm, 42 rows
  - {metric: dash_top_error_m, statistic: median, sensor: any, max: 0.0045}  # 2.31 mm, 41 rows (2.26 mm before the rises by rows of issue 31)
  - {metric: dash_top_error_m, statistic: p95, sensor: any, max: 0.0085}  # 5.65 mm, 41 rows (6.26 mm before the rises by rows of issue 31)
  # Pedals: the share of true pedals found (a centre within 5 cm), centre error
  - {metric: pedals_found_share, statistic: mean, sensor: walkaround, min: 1}  # 1.000, 4 rows
  - {metric: pedals_found_share, statistic: mean, sensor: views, min: 0.35}  # 0.375, 40 rows (0.325 before the pedals stood out of the surfaces around them, issue 31)
  # Measured again when scene 2's jittered Ranger was drawn anew (its brake's centre had been in
  # the wheel's well, a 2 cm sliver of pad as its truth; models/vehicle_features.cc):
  - {metric: pedal_centre_error_m, statistic: median, sensor: any, max: 0.019}  # 12.49 mm, 27 rows (15.21 mm before the pedals stood out of the surfaces around them, issue 31)
  - {metric: pedal_centre_error_m, statistic: p95, sensor: any, max: 0.0675}  # 44.81 mm, 27 rows (127.16 mm before the pedals stood out of the surfaces around them, issue 31)
  # Front/back and driver side: resolved and correct
  - {metric: front_resolved, statistic: rate, sensor: walkaround, min: 1}  # 1.000, 4 rows
  - {metric: front_resolved, statistic: rate, sensor: views, min: 0.97}  # 1.000, 40 rows
  - {metric: front_correct, statistic: rate, sensor: walkaround, min: 1}  # 1.000, 4 rows
  - {metric: front_correct, statistic: rate, sensor: views, min: 0.97}  # 1.000, 40 rows
  - {metric: driver_side_resolved, statistic: rate, sensor: views, when: rim_visible >= 0.5, min: 0.96}  # 1.000, 26 rows
  - {metric: driver_side_correct, statistic: rate, sensor: any, min: 0.96}  # 1.000, 30 rows
