# Paper p04 Fig. 10 (Sec. IV-C, "Scalability"), the paper's central claim: "A single non-cluttered test image is
# selected for each object ... Figure 10 plots the average (and standard deviation) detection time from 100 runs
# compared to the library size as the number of objects in the library increases from 1 to 10"; caption:
# "detection time increases by 1.7x-2.7x for 3 objects"; text: "the driver has a nearly linear average time,
# while the increase in time for detecting the wrench is 2.7x as the library size increases by 10x".
#
# Protocol: per target, one image of the target alone on the table (seeded; the scene's table edges are its only
# other edges); libraries of 1..10 objects that always hold the target (the target, then the other objects in the
# order listed below: p04_timing.h, LibraryObjects), each trained on its objects' views (its own 6 of 100 paths);
# per (target, library) `seeds` seeded searches (p04_edgelets' seeded pair order), no budget (the detector's
# 20000-pair default cap is replaced by none), each stopped at its first correct detection (label and IoU >= 0.5
# with the target's visible box). Time: the search until then (the line detector's time, the same for every
# library, is reported beside it and left out of the ratio); pairs tried until then (machine-independent);
# library size in entries and MB (payload, p04_timing.h Footprint). A search that never finds the target counts
# in `found` and not in the mean time.
#
# MACHINE-BOUND: run with --threads 1 on an idle machine for figures to publish (--threads 2 runs two searches
# at once on the 2 cores). The claims' deciding times are this machine's; the pairs-tried claims are not.
id: p04_fig10
title: "p04 Fig. 10: time to the first correct detection vs library size, 1 -> 10 objects (the central claim)"
task: p04_edgelet_timing
paper:
  citation: "Edgelet constellations for scalable detection of multiple texture-minimal objects (p04; title and authors not printed in our copy)"
  source: "Fig. 10, Sec. IV-C"
  published:
    - {quantity: "Fig. 10 text: wrench, detection time at 10 objects / at 1 object", value: 2.7, unit: "ratio", metric: "time_ratio/wrench",
       why: {kind: stand_in, text: "no search finds the procedural wrench in its uncluttered image at any library size (nor the driver); parts_box is found in 31-56 % of the searches"}}
    - {quantity: "Fig. 10 text: driver, detection time at 10 objects / at 1 object ('nearly linear average time'; no value printed)", unit: "ratio", metric: "time_ratio/driver",
       why: {kind: open, text: "the paper prints no value; 'nearly linear' may mean flat or proportional (notes, Sec. 10.12)"}}
    - {quantity: "Fig. 10 caption: detection time ratio for 10x the library, lower end (1.7x-2.7x for 3 objects)", value: 1.7, unit: "ratio", metric: "time_ratio/parts_box",
       why: {kind: protocol, text: "the caption's third object is not named; ours is parts_box, the first of Fig. 5's list (not chosen by any result)"}}
stand_in_note: >-
  The paper's ten objects are real tools photographed on a desk; ours are procedural textureless models of the
  same names (datasets/procedural/cad_tools.cpp), rendered with OSMesa. Training views: Fig. 5's 46-111
  hemisphere views per object (786 in all) at 0.85 m, each cut to the object on a grey background, as in
  p04_fig7. The test image per target: the target alone on the table (upright, random yaw) from a robot-head
  camera 0.5-1.1 m away, 640x480, 0.7 px defocus and 2.55 grey levels of noise. The paper's times are a 2011
  laptop's ("non-optimised C code"); ours this machine's, so the ratio, not the milliseconds, is compared.
  The detector is p04_edgelets (contrib FLD segments) at p04_fig7's operating point, eps 0.0628 and soft bins 0.25
  (validated on images of another seed; the `methods:` comment).
seed: 10
# The order in which objects join a library (after the target): Fig. 5's order.
objects: [parts_box, plier, wood, driver, wrench, stapler, e_driver, charger, hammer, block]
training:
  views: {kind: hemisphere, count: 20, radius_m: 0.85, min_elevation_deg: 10}  # count: without paper_view_counts
  paper_view_counts: true
images: {width: 640, height: 480}
mode: first_detection
# Full size: every object as target (the paper: "a single ... image is selected for each object"; its figure
# shows 3), the 10 library sizes, the paper's 100 runs each.
first_detection:
  targets: [parts_box, plier, wood, driver, wrench, stapler, e_driver, charger, hammer, block]
  library_sizes: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
  seeds: 100
evaluation: {iou_threshold: 0.5}
methods:
  # eps and bin_margin: p04_fig7's operating point (methods/README.md, p04_edgelets.h), chosen on validation
  # images of another seed (1001) by the mean detection rate at 1 FPPI, never on these images. The paper sets eps
  # once for all of Sec. IV ("the edgelet length is set to 10 pixels and eps is set to 0.02"), so every p04 figure
  # runs the one detector; alpha and greedy removal stay the detector's (Sec. III-D; only Fig. 7 sweeps alpha).
  - {name: p04_edgelets, params: {eps: 0.0628, bin_margin: 0.25}}
tolerances: {}
timing_noise_ratio: 1.5
# CI smoke test: seconds; 6 views per object, the figure's 3 targets, libraries of 1 and 2, 2 seeds.
quick:
  training: {views: {count: 6}, paper_view_counts: false}
  first_detection: {targets: [parts_box, driver, wrench], library_sizes: [1, 2], seeds: 2}
# Size `default` (criterion: README, "Three sizes"; p04's share of the default suite, issue 16): the figure's 3
# targets (driver and wrench, which the paper names, and parts_box, the first of Fig. 5's list) instead of all 10,
# every library size, the paper's 100 seeds and Fig. 5's views (3000 searches; 28 (target, size) libraries, 17 of
# them distinct, each trained once with its views' rank counts shared). Nothing is cut: each found share rests on
# 100 searches (Wilson half-width <= 9.6 points). 32 CPU-s, the largest part of p04's 110 (62 s wall at --threads 2
# on the shared machine, load ~12).
default:
  first_detection:
    targets: [parts_box, driver, wrench]
    library_sizes: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
    seeds: 100
