# Every catalog vehicle with what real carts and UTVs have (issue 31): a roll cage and often a
# roof, a dashboard lip over a recessed footwell, a column shroud, an instrument hump, gauges, a
# console, floors sloped up to 6 deg and from 0.25 to 0.45 m high, bench, bucket or three-cushion
# seats with sloped cushions and headrests, pedals under the lip and off the wheel's line, hanging
# pedals, curved hoods (a mesh), beds wider than the body, and a bag, a bottle or a jacket in the
# cab. Each feature is drawn per scene (models/vehicle_features.h lists them with their ranges;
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
