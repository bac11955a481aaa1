# Every catalog vehicle (the paper's seven utility vehicles and its golf cart), twice each, at a
# random pose in a parking lot with clutter, its spec jittered by up to 5 %, either drive side, a
# walkaround model, the paper's four views and two random heads around it, both sensors. The
# format's reference is scenarios/paper_golf_cart.yaml. About 30 s a scene on one core here.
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
