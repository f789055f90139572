# Beyond paper p14: the paper could only measure eps(G) (network vs its own input). Our clouds are rendered
# from known meshes, so every reconstruction is scored against the true surface the sensor saw, for the
# two GNGs and PCL's standard triangulations, as a function of the noise level. The paper's claim to test
# (Abstract, Secs. I and V): GNG "is able to cope with noise" and is "an attractive alternative to standard
# triangulation methods", which "tend to generate surfaces which are potentially overfitted with noise".
# Noise: the Kinect v1 model, plus isotropic Gaussian noise of added_sigma_mm per axis on the 3D points.
id: p14_groundtruth_vs_noise
title: "p14 beyond the paper: reconstructions vs the true surface, GNG vs PCL triangulations, over noise"
suite: nightly  # a study beyond the paper's own tables (README, "Three sizes")
task: surface_reconstruction
paper:
  citation: "C. A. Mueller, N. Hochgeschwender, P. G. Ploeger: Surface Reconstruction with Growing Neural Gas (2011)"
  source: "Claim of Abstract / Secs. I, V (no table)"
  published:
    - {quantity: "Chamfer to the true surface at added sigma 4 mm: modified GNG", unit: "mm", metric: "chamfer_mm/added_sigma_mm=4/p14_gng_modified", note: "claim: lower than the triangulations"}
    - {quantity: "Chamfer to the true surface at added sigma 4 mm: Fritzke GNG", unit: "mm", metric: "chamfer_mm/added_sigma_mm=4/p14_gng_fritzke"}
    - {quantity: "Chamfer to the true surface at added sigma 4 mm: greedy projection", unit: "mm", metric: "chamfer_mm/added_sigma_mm=4/pcl_greedy_projection"}
    - {quantity: "Chamfer to the true surface at added sigma 4 mm: Poisson (trimmed)", unit: "mm", metric: "chamfer_mm/added_sigma_mm=4/pcl_poisson"}
    - {quantity: "Chamfer to the true surface at added sigma 4 mm: marching cubes (Hoppe)", unit: "mm", metric: "chamfer_mm/added_sigma_mm=4/pcl_marching_cubes"}
    - {quantity: "Accuracy (mean distance to the true surface) at added sigma 4 mm: the noisy input points", unit: "mm", metric: "accuracy_mm/added_sigma_mm=4/input_points", note: "no reconstruction at all: the floor a denoising method must beat"}
stand_in_note: >-
  Procedural stand-ins for the paper's 7 categories (3 variants each; the paper had 10 real instances),
  one 640x480 view per instance from 1.0 m at 35 degrees elevation, Kinect v1 noise model, at most 1000
  random points, plus added isotropic noise 0-8 mm. Truth: the CAD mesh moved into the camera frame;
  its visible part = the triangles on which the noise-free render's points lie; visible surface points =
  the noise-free render's points. Distances are exact point-to-triangle distances (mm): accuracy =
  reconstruction (triangle samples every 2 mm + vertices) to the visible true triangles; completeness =
  visible true points to the reconstruction's triangles; Chamfer = their mean; Hausdorff = the larger
  maximum; coverage = visible points within 5 mm of the reconstruction. Triangle quality = mean radius
  ratio 2 r_in / r_circ. The PCL methods run with PCL's tutorial/default parameters (Poisson trimmed to
  1 cm of the samples, marching cubes ignoring voxels farther than 8 mm); the GNGs with the method's
  defaults (modified: stops at eps(G) < t_alpha; Fritzke: 100 neurons).
seed: 14
dataset: {kind: procedural, categories: [cup, can, box, bottle, bowl, plate, ball], instances_per_category: 3}
view: {kind: yaw_ring, count: 10, elevation_deg: 35, radius_m: 1.0}
camera: {width: 640, height: 480}
max_points: 1000
noise: {model: kinect, added_sigma_mm: [0, 1, 2, 4, 8]}
ground_truth: {enabled: true, coverage_tolerance_mm: 5, sample_spacing_mm: 2, score_input: true}
methods:
  - name: p14_gng_modified
  - name: p14_gng_fritzke
  - name: pcl_greedy_projection
  - name: pcl_poisson
  - name: pcl_marching_cubes
quick:
  dataset: {categories: [cup, box], instances_per_category: 1}
  noise: {added_sigma_mm: [0, 4]}
  camera: {width: 320, height: 240}
# Size `default` (scripts/run.sh, scripts/nightly.sh; criterion: README, "Three sizes"): as written (7
# categories x 3 instances x 5 noise levels); it runs in under 60 s (README, Measured).
default: {}
