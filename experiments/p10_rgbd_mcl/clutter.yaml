# Paper p10, issue 24 "Experiments" 3: clutter. The map leaves furniture and objects out on purpose
# (Sec. II: "non-planar clutter such as furniture ... is likely to move"); this file runs Table I's
# three runs through the bare building (no furniture, no objects: every return lies on a mapped
# plane) and through the furnished one (the clutter the map does not hold), a protocol sweep on
# building.furnished. Routes are planned on each variant's own occupancy grid, so the paths differ
# where furniture stands.
id: p10_clutter
title: "p10 clutter: Table I's runs through the bare vs the furnished building (the map holds neither's clutter)"
suite: nightly  # a study beyond the paper's own tables (README, "Three sizes")
task: p10_rgbd_mcl
paper:
  citation: "M. Fallon, J. Leonard: Robust 3D Monte Carlo Localization using an RGB-D Camera and a Semantic Building Model"
  source: "Sec. II (clutter left out of the map), Table I"
stand_in_note: >-
  As p10_table1 (experiments/p10_rgbd_mcl/table1.yaml), once with building.furnished false (the
  structure only) and once true (furniture and objects on every supporting surface, the worlds
  defaults).
protocol:
  sweep: {key: building.furnished, values: [false, true], name: furnished, label: "furnished building", metrics: [rms_2d_m, max_2d_m, within_fraction, diverged]}
seed: 10
building: {num_floors: 1, cells_x: 10, cells_y: 3, furnished: true}
building_seed: 7
floor: 0
# The paper's path letters (its Fig. 2; the text defines none) as five of the floor's 13 rooms (ids
# 1-13, 0 is the corridor), picked so the runs cover the corridor's length; the distances they give
# are in Table I's columns.
waypoints: {A: 1, B: 5, C: 7, D: 13, E: 10}
# Speeds: Table I's distance / duration (0.62, 0.87, 0.73 m/s); frames: Table I's duration at 10 Hz
# (a route longer than that is cut there).
runs:
  - name: man_portable
    platform: "Man Portable"
    path: ECDBCE
    # Head-bob (issue 24: +-3 deg, +-5 cm) as the route's sway at a walking cadence of 2 Hz (no paper
    # value; ~2 steps a second is a normal walk); chest height 1.3 m (the paper gives none).
    route: {speed_mps: 0.87, sensor_height_m: 1.3, hand_held: true, sway_translation_m: 0.05, sway_rotation_deg: 3.0,
            sway_frequency_hz: 2.0}
    # "occasional VO failure" (Sec. IV): two outages of 1 s and 2 s, below the 3 s the paper calls
    # survivable (no times given).
    vo: {outages: [{start_s: 20.0, end_s: 21.0}, {start_s: 60.0, end_s: 62.0}]}
    frames: 1010
  - name: quad_rotor
    platform: "Quad Rotor"
    path: ECDC
    # 0.8-2 m high, roll / pitch +-5 deg (issue 24): sway of 0.15 m and 5 deg about 1.4 m at the
    # route's default sway frequency (the route model sways all three axes alike: the height band is
    # narrowed to 1.25-1.55 m because a 0.3 m lateral sway takes the sensor into a wall within the
    # route's 0.35 m clearance).
    route: {speed_mps: 0.73, sensor_height_m: 1.4, hand_held: true, sway_translation_m: 0.15, sway_rotation_deg: 5.0}
    frames: 480
  - name: push_cart
    platform: "Push Cart"
    path: ACDBC
    route: {speed_mps: 0.62, sensor_height_m: 1.0}
    frames: 1530
seeds: 10
camera: {width: 640, height: 480}
initial: {sigma_xy_m: 0.3, sigma_yaw_deg: 10.0}
errors: {within_m: 0.5, divergence_m: 3.0, divergence_s: 5.0, claim_rms_m: 1.0}
plots: {size_px: 640}
methods:
  - name: p10_mcl_planes
  - name: p10_vo_only
tolerances: {}
timing_noise_ratio: 1.5
# CI smoke test: seconds; 2 seeds, 20 frames (2 s) of each run at 80 x 60.
quick:
  seeds: 2
  camera: {width: 80, height: 60}
  runs:
    - {name: man_portable, platform: "Man Portable", path: ECDBCE, frames: 20,
       route: {speed_mps: 0.87, sensor_height_m: 1.3, hand_held: true, sway_translation_m: 0.05, sway_rotation_deg: 3.0, sway_frequency_hz: 2.0},
       vo: {outages: [{start_s: 1.0, end_s: 1.3}]}}
    - {name: quad_rotor, platform: "Quad Rotor", path: ECDC, frames: 20,
       route: {speed_mps: 0.73, sensor_height_m: 1.4, hand_held: true, sway_translation_m: 0.15, sway_rotation_deg: 5.0}}
    - {name: push_cart, platform: "Push Cart", path: ACDBC, frames: 20, route: {speed_mps: 0.62, sensor_height_m: 1.0}}
  plots: {size_px: 320}
# Size `default` (criterion: README, "Three sizes": <= 60 s on 2 cores): 5 seeds of the first 20 s
# (200 frames) of each run at 160 x 120, for each of the two buildings.
default:
  seeds: 5
  camera: {width: 160, height: 120}
  runs:
    - {name: man_portable, platform: "Man Portable", path: ECDBCE, frames: 200,
       route: {speed_mps: 0.87, sensor_height_m: 1.3, hand_held: true, sway_translation_m: 0.05, sway_rotation_deg: 3.0, sway_frequency_hz: 2.0},
       vo: {outages: [{start_s: 15.0, end_s: 16.0}]}}
    - {name: quad_rotor, platform: "Quad Rotor", path: ECDC, frames: 200,
       route: {speed_mps: 0.73, sensor_height_m: 1.4, hand_held: true, sway_translation_m: 0.15, sway_rotation_deg: 5.0}}
    - {name: push_cart, platform: "Push Cart", path: ACDBC, frames: 200, route: {speed_mps: 0.62, sensor_height_m: 1.0}}
