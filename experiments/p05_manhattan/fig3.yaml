# Paper p05 Fig. 3: the normals the Manhattan frame is estimated from. PCL's integral-image normals
# (the paper's method, methods/p05_manhattan/normals.h: hole fill "only for smooth normal vector
# estimation of the true voxels", then pcl::IntegralImageNormalEstimation) against the "standard
# kd-Tree approach" with a 20 cm radius (pcl::NormalEstimation) and FALS (cv::rgbd::RgbdNormals, the
# paper's [17] "Badino et al."), on Fig. 8's rendered tours, scored against the renderer's exact
# normals: time per frame, error on planar pixels (where the paper calls the integral image
# "adequate"), at depth edges and creases ("artifacts on depth edges") and at the image border ("a
# margin around the outer boundaries": BORDER_POLICY_IGNORE vs MIRROR), with and without the hole
# fill, and the X / Y / Z / None labels at 5 degrees against the true room frame.
id: p05_fig3
title: "p05 Fig. 3: integral-image vs kd-tree (20 cm) vs FALS normals: time, error on planes / edges / border, labels"
task: p05_normals
paper:
  citation: "S. Olufs, M. Vincze (2011): semantic mapping of Manhattan-like structure with a Kinect (the title is not in the supplied text; working title in papers/notes/p05)"
  source: "Fig. 3 (captions: 100 ms vs 4500 ms, \"45x faster\") and Sec. III-A"
  published:
    - {quantity: "Fig. 3a: integral-image normals (PCL 0.9.0) per frame", value: 100, unit: "ms", metric: "normals_ms/integral",
       why: {kind: stand_in, text: "the paper's 2.2 GHz dual-core laptop with threaded code and PCL 0.9.0 at 640 x 480; ours one core of a shared 2-core VM, PCL 1.13, at the size in the banner"}}
    - {quantity: "Fig. 3b: kd-tree normals, 20 cm radius (PCL) per frame", value: 4500, unit: "ms", metric: "normals_ms/kdtree_20cm",
       why: {kind: stand_in, text: "as the integral row; the kd-tree's cost grows with the neighbours in 20 cm, i.e. with the square of the resolution"}}
    - {quantity: "Fig. 3 caption: the integral image is 45x faster than the kd-tree", value: 45, unit: "x", metric: "kdtree_over_integral_time",
       why: {kind: stand_in, text: "a ratio on the same machine, but at our resolution: below 640 x 480 the kd-tree's neighbour count falls with the square of the scale, the integral image's cost with it linearly per pixel"}}
stand_in_note: >-
  The paper's Fig. 3 shows one lab frame (Kinect v1, 640 x 480) without numbers beside the two
  timings. Ours: every 4th frame of Fig. 8's two rendered tours (experiments/p05_manhattan/fig8.yaml:
  furnished procedural buildings, the Kinect v1 noise model out to 7 m), scored against the
  renderer's exact normals, which the noisy pixels carry (the noise model resamples them with the
  depth). PCL 1.13's integral image has the border policy the paper's 0.9.0 lacked.
seed: 5
# Full size, as written: fig8's two tours of 772 poses (193 processed frames each) at 640 x 480.
sequences:
  - name: office_tour
    building: {num_floors: 1, cells_x: 4, cells_y: 3}
    building_seed: 21
    route: {speed_mps: 0.5, sensor_rate_hz: 25, sensor_height_m: 1.2, sensor_pitch_deg: 10}
    frames: 772
  - name: long_tour
    building: {num_floors: 1, cells_x: 6, cells_y: 3}
    building_seed: 22
    route: {speed_mps: 0.5, sensor_rate_hz: 25, sensor_height_m: 1.2, sensor_pitch_deg: 10}
    frames: 772
frame_step: 4
camera: {width: 640, height: 480}
noise: {model: kinect, max_range_m: 7.0}
normal_methods:
  # normals.h's defaults (PCL 1.13's: average 3D gradient, 10 px window, 0.02 depth change factor,
  # border ignore; diffusion hole fill): what fig8 and the clutter sweep use.
  - {name: integral, kind: integral}
  - {name: integral_mirror, kind: integral, params: {border: mirror}}
  - {name: integral_no_fill, kind: integral, params: {hole_fill: none}}
  - {name: kdtree_20cm, kind: kdtree, params: {radius_m: 0.2}}
  # RgbdNormals' default window (5 px).
  - {name: fals, kind: fals, params: {window_px: 5}}
# Planar: every pixel the integral image's 10 px window reads (6 px either side: its central
# differences reach one pixel past the window's half-size) holds one true normal within 1 degree;
# border: the whole window from the image's edge, the margin PCL's BORDER_POLICY_IGNORE leaves
# without normals (normal_metrics.h defaults).
classes: {planar_radius_px: 6, planar_angle_deg: 1.0, border_px: 10}
within_deg: 5.0
label_deg: 5.0
tolerances: {}
timing_noise_ratio: 1.5
# CI smoke test: seconds; 3 processed frames of one tour at 80 x 60.
quick:
  sequences:
    - {name: office_tour, building: {num_floors: 1, cells_x: 4, cells_y: 3}, building_seed: 21,
       route: {speed_mps: 0.5, sensor_rate_hz: 25, sensor_height_m: 1.2, sensor_pitch_deg: 10}, frames: 12}
  camera: {width: 80, height: 60}
# Size `default` (scripts/run.sh, scripts/nightly.sh; criterion: README, "Three sizes": <= 60 s on 2
# cores): both tours' first 48 poses (12 processed frames each) at 320 x 240; the kd-tree is most of
# the time. The metrics are pooled over pixels (hundreds of thousands per class), not proportions
# of frames.
default:
  sequences:
    - {name: office_tour, building: {num_floors: 1, cells_x: 4, cells_y: 3}, building_seed: 21,
       route: {speed_mps: 0.5, sensor_rate_hz: 25, sensor_height_m: 1.2, sensor_pitch_deg: 10}, frames: 48}
    - {name: long_tour, building: {num_floors: 1, cells_x: 6, cells_y: 3}, building_seed: 22,
       route: {speed_mps: 0.5, sensor_rate_hz: 25, sensor_height_m: 1.2, sensor_pitch_deg: 10}, frames: 48}
  camera: {width: 320, height: 240}
