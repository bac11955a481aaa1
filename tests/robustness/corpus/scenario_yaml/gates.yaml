# What CI grades (the CTest test scenarios/gates, label accuracy): four catalog vehicles of
# different sizes at random poses with clutter, jittered specs, either drive side, the paper's
# four views and one random head, both sensors; then `ingress gate` on the batch against the
# gates below. The format's reference is scenarios/paper_golf_cart.yaml.
#
# Each threshold is the value measured on this scenario (seed 5, the numbers in each comment)
# with a margin, so that a change that makes an estimate worse fails CI. Tighten a gate past its
# measured value and `ingress gate` fails naming it (tests/tools/ingress_run_test.cc shows it).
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
  # measured: 4 of 4 vehicles found; max 13.6 mm, max 0.26 deg
  - {metric: vehicle_found, statistic: rate, sensor: walkaround, min: 1.0}
  - {metric: rect_centre_error_m, statistic: max, sensor: walkaround, max: 0.04}
  - {metric: rect_heading_error_deg, statistic: max, sensor: walkaround, max: 1.5}
  # measured: 40 of 40 views registered, median 12.5 mm and 0.26 deg
  - {metric: registered, statistic: rate, sensor: views, min: 0.95}
  - {metric: reg_translation_error_m, statistic: median, sensor: views, max: 0.025}
  - {metric: reg_yaw_error_deg, statistic: median, sensor: views, max: 0.6}
  # measured: found in 26 of 26 views with >= 30 % of it visible; height p95 5.7 mm; reach p95 24 mm
  - {metric: floor_found, statistic: rate, sensor: views, when: floor_visible >= 0.3, min: 0.9}
  - {metric: floor_height_error_m, statistic: p95, sensor: any, max: 0.012}
  - {metric: floor_beyond_m, statistic: p95, sensor: any, max: 0.04}
  # measured: found in 24 of 26 views with >= half the rim visible; diameter median 5.3 mm,
  # centre median 19 mm, tilt median 0.20 deg
  - {metric: wheel_found, statistic: rate, sensor: views, when: rim_visible >= 0.5, min: 0.85}
  - {metric: wheel_diameter_error_m, statistic: median, sensor: any, max: 0.01}
  - {metric: wheel_centre_error_m, statistic: median, sensor: any, max: 0.03}
  - {metric: wheel_tilt_error_deg, statistic: median, sensor: any, max: 1}
  # measured: no wheel found in the one view that saw no rim point
  - {metric: wheel_found, statistic: max, sensor: views, when: rim_visible <= 0, max: 0}
  # measured: seat height median 1.1 mm in the 31 rows that found it; dashboard top median 3.2 mm
  - {metric: seat_height_error_m, statistic: median, sensor: any, max: 0.005}
  - {metric: dash_top_error_m, statistic: median, sensor: any, max: 0.01}
  # measured: front right on 4 of 4 models; driver side right in 27 of 27 rows
  - {metric: front_correct, statistic: rate, sensor: walkaround, min: 1.0}
  - {metric: driver_side_correct, statistic: rate, sensor: any, min: 0.9}
