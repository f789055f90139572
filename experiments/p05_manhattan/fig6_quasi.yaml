# Paper p05 Fig. 6 on its quasi-Manhattan tours (Sec. IV: 4 of the 7 tours; issue 21: "Quasi tours
# apart"): fig6.yaml's four mappers, (a) PCL ICP on the raw clouds, (b) PCL ICP on the Manhattan-de-
# rotated clouds, (c) the paper's label-constrained ICP and (d) PCL point-to-plane ICP (beyond the
# paper), through buildings whose cross walls are 5, 10, 15 and 20 degrees off square to the corridor
# walls: the Manhattan assumption of (b) and (c) does not hold across a whole tour. Metrics as
# fig6.yaml's (heading drift against the distance travelled, ATE / RPE, ICP iterations, the map's RMS
# to the true structure, a top-down map PNG per method); protocol and parameters as fig6.yaml's.
id: p05_fig6_quasi
title: "p05 Fig. 6, quasi-Manhattan tours: map heading drift, PCL ICP raw / de-rotated vs label-constrained ICP (+ point to plane)"
suite: nightly  # fig6.yaml's quasi tours, which p05's default-suite share cannot hold (README, "Three sizes")
task: sequence_odometry
paper:
  citation: "S. Olufs, M. Vincze (2011): semantic mapping of Manhattan-like structure with a Kinect (the title is not in the supplied text; working title in papers/notes/p05)"
  source: "Fig. 6 and Sec. IV text (qualitative: no printed numbers)"
stand_in_note: >-
  The paper's 4 quasi-Manhattan lab tours (walls "not aligned orthogonally to each other", by how much
  not given; issue 21: 5-20 degrees) are replaced by 4 Kinect v1 tours rendered by OSMesa through
  furnished procedural buildings whose cross walls are sheared 5, 10, 15 and 20 degrees off square
  (datasets/worlds BuildingParams::cross_wall_angle_deg 85, 80, 75, 70; corridor walls along world x)
  with the Nguyen 2012 noise model out to 7 m; the camera at 1.2 m, pitched 10 degrees down, at
  0.5 m/s and 25 Hz with every 4th frame processed. The truth is the exact rendered pose.
seed: 6
# Full size, as written: fig6.yaml's four quasi-Manhattan tours of 772 poses at 0.5 m/s at the
# Kinect's native 640 x 480.
sequences:
  - name: quasi_05deg
    building: {num_floors: 1, cells_x: 4, cells_y: 3, cross_wall_angle_deg: 85}
    building_seed: 23
    route: {speed_mps: 0.5, sensor_rate_hz: 25, sensor_height_m: 1.2, sensor_pitch_deg: 10}
    frames: 772
  - name: quasi_10deg
    building: {num_floors: 1, cells_x: 6, cells_y: 3, cross_wall_angle_deg: 80}
    building_seed: 24
    route: {speed_mps: 0.5, sensor_rate_hz: 25, sensor_height_m: 1.2, sensor_pitch_deg: 10}
    frames: 772
  - name: quasi_15deg
    building: {num_floors: 1, cells_x: 4, cells_y: 3, cross_wall_angle_deg: 75}
    building_seed: 25
    route: {speed_mps: 0.5, sensor_rate_hz: 25, sensor_height_m: 1.2, sensor_pitch_deg: 10}
    frames: 772
  - name: quasi_20deg
    building: {num_floors: 1, cells_x: 6, cells_y: 3, cross_wall_angle_deg: 70}
    building_seed: 26
    route: {speed_mps: 0.5, sensor_rate_hz: 25, sensor_height_m: 1.2, sensor_pitch_deg: 10}
    frames: 772
frame_step: 4
camera: {width: 640, height: 480}
noise: {model: kinect, max_range_m: 7.0}
rpe: {delta_s: 1.0}
plots: {size_px: 640, error_samples: 50}
methods:
  - {name: p05_pcl_icp_raw, label: a_pcl_icp_raw}
  - {name: p05_pcl_icp_derotated, label: b_pcl_icp_derotated}
  - {name: p05_constrained_icp_mapper, label: c_constrained_icp}
  - {name: p05_pcl_point_to_plane, label: d_point_to_plane}
claims:
  - id: fig6_constrained_drifts_less_quasi
    statement: "Fig. 6 / Sec. IV: the geometric-constrained ICP has a much smaller angular drift than standard PCL ICP (quasi-Manhattan tours)"
    better: c_constrained_icp
    than: [a_pcl_icp_raw, b_pcl_icp_derotated]
    tours: quasi
tolerances: {}
timing_noise_ratio: 1.5
# CI smoke test: seconds; 24 poses (6 processed frames) of one quasi tour at 80 x 60.
quick:
  sequences:
    - {name: quasi_15deg, building: {num_floors: 1, cells_x: 4, cells_y: 3, cross_wall_angle_deg: 75}, building_seed: 25,
       route: {speed_mps: 0.5, sensor_rate_hz: 25, sensor_height_m: 1.2, sensor_pitch_deg: 10}, frames: 24}
  camera: {width: 80, height: 60}
  plots: {size_px: 320, error_samples: 10}
# Size `default` (scripts/nightly.sh; criterion: README, "Three sizes": a nightly file <= 60 s on 2
# cores): the four tours' first 320 poses (80 processed frames, 6 m each, as fig6.yaml's default office
# tour), one trial per core, at 80 x 60; one sample per (tour, method): the claim's intervals are over
# the four tours.
default:
  sequences:
    - {name: quasi_05deg, building: {num_floors: 1, cells_x: 4, cells_y: 3, cross_wall_angle_deg: 85}, building_seed: 23,
       route: {speed_mps: 0.5, sensor_rate_hz: 25, sensor_height_m: 1.2, sensor_pitch_deg: 10}, frames: 320}
    - {name: quasi_10deg, building: {num_floors: 1, cells_x: 6, cells_y: 3, cross_wall_angle_deg: 80}, building_seed: 24,
       route: {speed_mps: 0.5, sensor_rate_hz: 25, sensor_height_m: 1.2, sensor_pitch_deg: 10}, frames: 320}
    - {name: quasi_15deg, building: {num_floors: 1, cells_x: 4, cells_y: 3, cross_wall_angle_deg: 75}, building_seed: 25,
       route: {speed_mps: 0.5, sensor_rate_hz: 25, sensor_height_m: 1.2, sensor_pitch_deg: 10}, frames: 320}
    - {name: quasi_20deg, building: {num_floors: 1, cells_x: 6, cells_y: 3, cross_wall_angle_deg: 70}, building_seed: 26,
       route: {speed_mps: 0.5, sensor_rate_hz: 25, sensor_height_m: 1.2, sensor_pitch_deg: 10}, frames: 320}
  camera: {width: 80, height: 60}
