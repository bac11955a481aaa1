# Every catalog vehicle (the paper's seven utility vehicles and its golf cart), twice each, at a
# random pose in a parking lot with clutter, its spec jittered by up to 5 %, either drive side, a
# walkaround model, the paper's four views and two random heads around it, both sensors. The
# format's reference is scenarios/paper_golf_cart.yaml. About 20 CPU-s a scene here.
name: catalog_sweep
seed: 11
count: 16
vehicles: [bobcat_4200, cushman_hauler_800, deere_gator_hpx, deere_r_gator, golf_cart,
           honda_big_red, kawasaki_mule_4000, polaris_ranger_ev]
drive: random
jitter: 0.05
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

# Every part the harness grades has gates: the vehicle rectangle, registration, floor,
# steering wheel, seat, dashboard, pedals, front/back and driver side. Each is set at the value
# this scenario gives now (in each comment: the measured value and the rows it is over) with a
# stated margin, so that a change that makes any part worse fails:
#   errors: 1.5 times the measured value, and at least 2 mm (0.2 deg) more, rounded up to 0.5 mm
#           (0.05 deg); medians and, over 30 rows or more, the 95th percentile, else the maximum;
#   rates and mean shares: one more miss than measured over 10 rows or more (rate - 1/rows,
#           rounded down to 0.01), none over fewer; no wheel where no rim point was seen.
# Not run by CI (16 scenes, about 6 CPU-minutes): `ingress run scenarios/catalog_sweep.yaml --out
# sweep` then `ingress gate sweep`.
gates:
  # The vehicle rectangle (the model)
  - {metric: vehicle_found, statistic: rate, sensor: walkaround, min: 0.93}  # 1.000, 16 rows
  - {metric: rect_centre_error_m, statistic: max, sensor: walkaround, max: 0.042}  # 26.44 mm, 16 rows (17.18 before the bounds admitted brush guards and open tailgates)
  - {metric: rect_heading_error_deg, statistic: max, sensor: walkaround, max: 0.85}  # 0.55 deg, 16 rows
  - {metric: rect_length_error_m, statistic: max, sensor: walkaround, max: 0.0705}  # 45.63 mm, 16 rows (26.21 before the wider bounds)
  - {metric: rect_width_error_m, statistic: max, sensor: walkaround, max: 0.06}  # 39.79 mm, 16 rows (25.27 mm before, when the walkaround's loop was held together; the rectangle's refinement stops short on the more accurate model, docs/measurements.md)
  # Registration (views)
  - {metric: registered, statistic: rate, sensor: views, min: 0.96}  # 0.974, 192 rows
  - {metric: reg_translation_error_m, statistic: median, sensor: views, max: 0.007}  # 4.42 mm, 187 rows
  - {metric: reg_translation_error_m, statistic: p95, sensor: views, max: 0.0315}  # 20.86 mm, 187 rows
  - {metric: reg_yaw_error_deg, statistic: median, sensor: views, max: 0.3}  # 0.07 deg, 187 rows
  - {metric: reg_yaw_error_deg, statistic: p95, sensor: views, max: 0.75}  # 0.50 deg, 187 rows
  # Floor: found where 30 % of it is visible, height, reach past the true floor
  - {metric: floor_found, statistic: rate, sensor: walkaround, min: 0.93}  # 1.000, 16 rows
  - {metric: floor_found, statistic: rate, sensor: views, when: floor_visible >= 0.3, min: 0.99}  # 1.000, 133 rows
  - {metric: floor_height_error_m, statistic: median, sensor: any, max: 0.0035}  # 1.19 mm, 177 rows
  - {metric: floor_height_error_m, statistic: p95, sensor: any, max: 0.014}  # 9.04 mm, 177 rows
  - {metric: floor_beyond_m, statistic: p95, sensor: any, max: 0.0275}  # 18.32 mm, 174 rows (18.29 mm before the cabin fixes of issue 31)
  # Steering wheel: found where half the rim is visible, none where none is; centre, diameter, tilt
  - {metric: wheel_found, statistic: rate, sensor: walkaround, min: 0.93}  # 1.000, 16 rows
  - {metric: wheel_found, statistic: rate, sensor: views, when: rim_visible >= 0.5, min: 0.96}  # 0.971, 103 rows
  - {metric: wheel_found, statistic: max, sensor: views, when: rim_visible <= 0, max: 0}  # 0, 24 rows
  - {metric: wheel_centre_error_m, statistic: median, sensor: any, max: 0.01}  # 6.47 mm, 122 rows
  - {metric: wheel_centre_error_m, statistic: p95, sensor: any, max: 0.038}  # 25.21 mm, 122 rows
  - {metric: wheel_diameter_error_m, statistic: median, sensor: any, max: 0.004}  # 1.96 mm, 122 rows
  - {metric: wheel_diameter_error_m, statistic: p95, sensor: any, max: 0.023}  # 15.08 mm, 122 rows
  - {metric: wheel_tilt_error_deg, statistic: median, sensor: any, max: 0.4}  # 0.16 deg, 122 rows
  - {metric: wheel_tilt_error_deg, statistic: p95, sensor: any, max: 1.85}  # 1.22 deg, 122 rows
  # Seat: found where front/back is resolved; front edge, height
  - {metric: seat_found, statistic: rate, sensor: any, when: front_resolved >= 1, min: 0.91}  # 0.916, 203 rows (0.921 before the rises by rows of issue 31)
  - {metric: seat_front_error_m, statistic: median, sensor: any, max: 0.019}  # 12.53 mm, 186 rows (19.82 mm before the rises by rows of issue 31)
  - {metric: seat_front_error_m, statistic: p95, sensor: any, max: 0.034}  # 22.46 mm, 186 rows (46.62 mm before the rises by rows of issue 31)
  - {metric: seat_height_error_m, statistic: median, sensor: any, max: 0.003}  # 0.91 mm, 186 rows (0.89 mm before the rises by rows of issue 31)
  - {metric: seat_height_error_m, statistic: p95, sensor: any, max: 0.006}  # 3.50 mm, 185 rows (3.29 mm before the cabin fixes of issue 31)
  # Dashboard: found where front/back is resolved; face, top
  - {metric: dash_found, statistic: rate, sensor: any, when: front_resolved >= 1, min: 0.85}  # 0.857, 203 rows (0.823 before the rises by rows of issue 31)
  - {metric: dash_rear_error_m, statistic: median, sensor: any, max: 0.0255}  # 16.98 mm, 174 rows (16.61 mm before the rises by rows of issue 31)
  - {metric: dash_rear_error_m, statistic: p95, sensor: any, max: 0.0555}  # 36.98 mm, 174 rows (41.04 mm before the rises by rows of issue 31)
  - {metric: dash_top_error_m, statistic: median, sensor: any, max: 0.0035}  # 1.42 mm, 174 rows (1.37 mm before the rises by rows of issue 31)
  - {metric: dash_top_error_m, statistic: p95, sensor: any, max: 0.0105}  # 6.71 mm, 165 rows (378.12 mm before the cabin fixes of issue 31)
  # Pedals: the share of true pedals found (a centre within 5 cm), centre error
  - {metric: pedals_found_share, statistic: mean, sensor: walkaround, min: 0.9}  # 0.969, 16 rows (0.781 before the pedals stood out of the surfaces around them, issue 31)
  - {metric: pedals_found_share, statistic: mean, sensor: views, min: 0.36}  # 0.369, 187 rows (0.302 before the pedals stood out of the surfaces around them, issue 31)
  - {metric: pedal_centre_error_m, statistic: median, sensor: any, max: 0.0295}  # 19.45 mm, 116 rows (18.45 mm before the pedals stood out of the surfaces around them, issue 31)
  - {metric: pedal_centre_error_m, statistic: p95, sensor: any, max: 0.0645}  # 42.84 mm, 116 rows (46.32 mm before the pedals stood out of the surfaces around them, issue 31)
  # Front/back and driver side: resolved and correct
  - {metric: front_resolved, statistic: rate, sensor: walkaround, min: 0.93}  # 1.000, 16 rows
  - {metric: front_resolved, statistic: rate, sensor: views, min: 0.99}  # 1.000, 187 rows
  - {metric: front_correct, statistic: rate, sensor: walkaround, min: 0.93}  # 1.000, 16 rows
  - {metric: front_correct, statistic: rate, sensor: views, min: 0.99}  # 1.000, 187 rows
  - {metric: driver_side_resolved, statistic: rate, sensor: views, when: rim_visible >= 0.5, min: 0.96}  # 0.971, 103 rows
  - {metric: driver_side_correct, statistic: rate, sensor: any, min: 0.99}  # 1.000, 122 rows
