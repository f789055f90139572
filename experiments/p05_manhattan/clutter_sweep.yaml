# Paper p05, the MSAC variant's claim (Sec. III-B, Sec. IV): its constant outlier cost makes it "favor
# the dominant system rather than a valid random one as long the dominant one is also the largest one
# in the data", so it finds the room's frame where "a box that is not aligned with a wall" would catch
# the plain MSAC. Every processed frame of Fig. 8's tours gets one off-axis box (a cube standing on
# the floor ahead of the camera, turned 10-45 degrees about the vertical off the walls, sized so its
# silhouette covers a set share of the image; datasets/worlds/clutter_boxes.h); the share is swept
# over 0-50 % (issue 21). Per scorer and budget K: the share of frames whose estimate is nearer the
# box's frame than the room's ("locked on the box"), and the error to the room's frame. At share 0
# no box is drawn and the lock share is the control: estimates nearer a frame turned as a box would be.
id: p05_clutter_sweep
title: "p05 clutter sweep: off-axis box at 0-50 % of the image, frames locked on the box per scorer"
suite: nightly  # a study beyond the paper's own tables (README, "Three sizes")
task: p05_manhattan
paper:
  citation: "S. Olufs, M. Vincze (2011): semantic mapping of Manhattan-like structure with a Kinect (the title is not in the supplied text; working title in papers/notes/p05)"
  source: "Sec. III-B (the variant's outlier cost) and Sec. IV (boxes not aligned with the walls; no numbers)"
  claims:
    - id: variant_resists_box_10pct
      statement: "Sec. III-B / IV: the variant finds the dominant frame where plain MSAC locks on an unaligned box (box at 10 % of the image, K = 512)"
      higher: {name: "MSAC locked on the box", successes: "locked_box_count@K512/msac@box_share=0.1", n: "samples/msac@box_share=0.1"}
      than: {name: "variant locked on the box", successes: "locked_box_count@K512/variant@box_share=0.1", n: "samples/variant@box_share=0.1"}
    - id: variant_resists_box_20pct
      statement: "Sec. III-B / IV: the variant finds the dominant frame where plain MSAC locks on an unaligned box (box at 20 % of the image, K = 512)"
      higher: {name: "MSAC locked on the box", successes: "locked_box_count@K512/msac@box_share=0.2", n: "samples/msac@box_share=0.2"}
      than: {name: "variant locked on the box", successes: "locked_box_count@K512/variant@box_share=0.2", n: "samples/variant@box_share=0.2"}
    - id: variant_resists_box_30pct
      statement: "Sec. III-B / IV: the variant finds the dominant frame where plain MSAC locks on an unaligned box (box at 30 % of the image, K = 512)"
      higher: {name: "MSAC locked on the box", successes: "locked_box_count@K512/msac@box_share=0.3", n: "samples/msac@box_share=0.3"}
      than: {name: "variant locked on the box", successes: "locked_box_count@K512/variant@box_share=0.3", n: "samples/variant@box_share=0.3"}
    - id: variant_resists_box_40pct
      statement: "Sec. III-B / IV: the variant finds the dominant frame where plain MSAC locks on an unaligned box (box at 40 % of the image, K = 512)"
      higher: {name: "MSAC locked on the box", successes: "locked_box_count@K512/msac@box_share=0.4", n: "samples/msac@box_share=0.4"}
      than: {name: "variant locked on the box", successes: "locked_box_count@K512/variant@box_share=0.4", n: "samples/variant@box_share=0.4"}
stand_in_note: >-
  The paper's lab boxes ("randomly scattered ... not aligned to the dominant Manhattan system", no
  sizes or shares given) are replaced by one cube per processed frame of Fig. 8's rendered tours
  (experiments/p05_manhattan/fig8.yaml: furnished procedural buildings, every wall axis-aligned, the
  Kinect v1 noise model out to 7 m), standing on the floor 1.5-3 m ahead of the camera, turned
  10-45 degrees about the vertical off the walls (a box resting on the floor shares the floor's axis
  with the room), sized so its silhouette covers the swept share of the image; a view where no such
  box fits clear of walls and furniture is not scored (unplaced_frames). The box's frame, the room's
  turned by its yaw, is the truth of "locked on the box". The box's share of the scored normals
  (box_normal_share) is what the scorers see.
protocol:
  sweep: {key: clutter.box_share, values: [0, 0.1, 0.2, 0.3, 0.4, 0.5], name: box_share,
          label: "box silhouette, share of the image",
          metrics: [locked_box@K512, locked_box@K192, mean_error_deg@K512, box_pixel_share, box_normal_share, unplaced_frames]}
seed: 5
# Full size, as written: fig8's two tours of 772 poses (193 processed frames each, the paper's sample
# tour of ~30 s) at the Kinect's native 640 x 480.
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
msac: {threshold_deg: 5, outlier_multiplier: 10}
clutter: {box_share: 0.3}
# Fig. 8's x axis; K = 512 decides the claims (where the paper's variant converges), 192 is its timed
# budget.
budgets: [32, 64, 128, 192, 256, 384, 512, 768, 1024, 1536, 2048]
scorers: [ransac, msac, variant]
# One sample sequence per frame: each frame has its own box, so frames are the independent samples
# the claims' intervals count (several seeds of one frame would share its box).
seeds: 1
share_deg: 2.0
tolerances: {}
timing_noise_ratio: 1.5
# CI smoke test: seconds; 3 processed frames of one tour at 80 x 60.
quick:
  sequences:
    - {name: office_tour, building: {num_floors: 1, cells_x: 4, cells_y: 3}, building_seed: 21,
       route: {speed_mps: 0.5, sensor_rate_hz: 25, sensor_height_m: 1.2, sensor_pitch_deg: 10}, frames: 12}
  camera: {width: 80, height: 60}
  budgets: [64, 192, 512]
# Size `default` (scripts/run.sh, scripts/nightly.sh; criterion: README, "Three sizes": <= 60 s on 2
# cores): both tours' first 192 poses (48 processed frames each: 96 frames per share, above the 93 of
# the floor; half-width <= 10 points at p = 0.5 less the unplaced frames) at 320 x 240, the budgets
# up to the claims' 512 (each frame scores one pass of the largest budget).
default:
  sequences:
    - {name: office_tour, building: {num_floors: 1, cells_x: 4, cells_y: 3}, building_seed: 21,
       route: {speed_mps: 0.5, sensor_rate_hz: 25, sensor_height_m: 1.2, sensor_pitch_deg: 10}, frames: 192}
    - {name: long_tour, building: {num_floors: 1, cells_x: 6, cells_y: 3}, building_seed: 22,
       route: {speed_mps: 0.5, sensor_rate_hz: 25, sensor_height_m: 1.2, sensor_pitch_deg: 10}, frames: 192}
  camera: {width: 320, height: 240}
  budgets: [32, 64, 128, 192, 256, 384, 512]
