# The catalog sweep (catalog_sweep.yaml: every catalog vehicle twice, random poses, clutter, either
# drive side, the paper's four views and two random heads) seen by a Unitree G1's head: its
# RealSense D435i and its upside-down Livox Mid-360 (sensors_sim/heads.h), the walkaround model
# fused from D435i frames, the floor classified in the band of its own noise (perception: below). The Mid-360 integrates one 10 Hz frame (0.1 s); `--set
# mid360.integration_time=0.5` (or 1) integrates longer. Not run by CI (16 scenes):
# `ingress run scenarios/catalog_sweep_g1.yaml --out sweep_g1`, then `ingress report sweep_g1`.
name: catalog_sweep_g1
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
head: g1
walkaround:
  frames: 100
views:
  presets: all
  random: 2
# The Mid-360's floor spreads 2-3 cm: its cells are classified in its own noise band.
perception:
  floor.noise_band_rounds: 4
