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
gates:
  - metric: registered
    statistic: rate
    sensor: views
    min: 1.0
  - metric: floor_height_error_m
    statistic: max
    sensor: any
    max: 0.01
