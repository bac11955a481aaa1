# An example labels file: the golf cart's, as `ingress model golf_cart --as-mesh --out DIR`
# writes it beside DIR/vehicle.urdf and DIR/meshes/*.stl. Copy it beside your own model, point
# `model:` at it, set scale and axes, and measure each part in your CAD tool or viewer.
# Required: format, version, vehicle, drive, floor, seat, dashboard, steering_wheel.
# Optional: model, scale, up_axis, forward_axis, footprint, pedals, parts, seat.depth,
# steering_wheel.spoke_angles_deg.
#
# The ground truth of an imported vehicle (ingress model import, models/vehicle_labels.h).
# Metres in REP-103 axes (+x forward, +y left, +z up) with the model file's origin,
# after scale and the axis correction; angles in degrees.
format: ingress.labels
version: 1
vehicle: golf_cart
model: vehicle.urdf
scale: 1          # metres per model unit (0.001 for a model in millimetres)
up_axis: +z       # the model's up and forward axes (many models are +y up)
forward_axis: +x
drive: left
# The footprint rectangle; left out, it is the model's bounding box.
footprint: {x: 0, y: 0, length: 2.3241, width: 1.20015}
floor: {height: 0.28, x_min: 0.01205, x_max: 0.46205, y_min: -0.5, y_max: 0.5}
seat:
  cushion: {min: [-0.43795, -0.525, 0.5], max: [0.01205, 0.525, 0.62]}
  depth: 0.45
  back_angle_deg: 15
dashboard: {rear_x: 0.46205, top_z: 0.8, y_min: -0.5, y_max: 0.5}
steering_wheel:
  centre: [0.21205, 0.25, 1.11]
  normal: [-0.766044, 0, 0.642788]   # toward the driver
  radius: 0.173   # of the rim's centreline
  tube_radius: 0.014
  spoke_angles_deg: [90, 180, 270]   # from the wheel's 12 o'clock toward +y
pedals:
  - {min: [0.36705, 0.13, 0.28], max: [0.39705, 0.21, 0.4]}
  - {min: [0.36705, 0.29, 0.28], max: [0.39705, 0.37, 0.4]}
# Which link (URDF), geom or body (MJCF) or mesh is which part; unnamed pieces take the
# label their name starts with (wheel_front_left: wheel), else body.
parts:
  wheel_front_left: wheel
  wheel_front_right: wheel
  wheel_rear_left: wheel
  wheel_rear_right: wheel
  body: body
  floor: floor
  seat_cushion: seat_cushion
  seat_back: seat_back
  dashboard: dashboard
  hood: hood
  steering_column: steering_column
  steering_hub: steering_hub
  steering_rim: steering_rim
  steering_spokes: steering_spoke
  pedal_1: pedal
  pedal_2: pedal
  cargo_bed: cargo_bed
