# Sanity experiment (issue "Synthetic and real data"): render the procedural CAD library from the
# level-1 icosahedron (42 views, the count paper p01 uses), check the GL depth against analytic ray
# distances from the CPU ray caster, and report render throughput. No paper: the "published" values
# are the goals the issue sets.
id: sanity_render_roundtrip
title: "Renderer round trip: OSMesa depth vs analytic ray casting, and throughput"
suite: nightly  # a sanity check of the shared pieces, no paper table
task: render_check
paper:
  citation: "perceptbench sanity check (no paper); goals from issue 3"
  source: "Renderer goals"
  published:
    - quantity: "co-valid pixels within 0.5 mm of the analytic depth (worst model)"
      value: 1.0
      unit: "fraction"
      metric: depth_within_tolerance_min
      note: "Goal: depth exact to the mesh. Pixels where only one of GL and the ray caster sees the surface (silhouette ties) count in pixel agreement instead."
    - quantity: "render throughput at 150x150, one core, incl. read-back and unprojection"
      value: 300
      unit: "views/s"
      metric: views_per_second
      note: "Goal from issue 3 (PCL's VTK renderer: ~42 views/s on the same machine, ~24 ms a view). Our library meshes are smaller than the 16k-triangle YCB mustard bottle the goal names; see tests/bench for that mesh."
      why: {kind: protocol, text: "not a paper number: issue 3's lower bound of 300 views/s, exceeded (and on smaller meshes than the goal names)"}
stand_in_note: >-
  Procedural meshes stand in for CAD models; the reference is our own CPU ray caster (double
  precision, Moller-Trumbore), so this checks the GL path against independent geometry code, not
  against a physical sensor. No sensor noise is applied.
seed: 1
repeats: 3
dataset:
  kind: procedural
  categories: [cylinder, can, ball, box, book, open_box, mug, cup, bowl, plate, bottle, cone, torus, die]
  instances_per_category: 2
views:
  kind: icosahedron_vertices
  level: 1
  radius_m: 1.0
camera:
  width: 150
  height: 150
checks:
  depth_tolerance_mm: 0.5
tolerances:
  depth_within_tolerance_min: 0.001
  pixel_agreement_min: 0.001
  depth_error_max_mm: 0.5
timing_noise_ratio: 1.5
quick:
  repeats: 1
  dataset:
    categories: [box, mug, bowl, bottle, torus]
    instances_per_category: 1
# Size `default` (scripts/run.sh, scripts/nightly.sh; criterion: README, "Three sizes"): as written; it
# runs in under 60 s (README, Measured).
default: {}
