#include "experiments/families/classification.h"
#include "experiments/families/image_retrieval/textured_retrieval.h"
#include "experiments/families/p01_cvfh/osd_segmentation.h"
#include "experiments/families/p01_cvfh/tabletop_recognition.h"
#include "experiments/families/p03_lidar_templates/p03_lidar_family.h"
#include "experiments/families/p04_edgelets/p04_clusters.h"
#include "experiments/families/p04_edgelets/p04_detection.h"
#include "experiments/families/p04_edgelets/p04_timing_family.h"
#include "experiments/families/p05_manhattan/p05_manhattan.h"
#include "experiments/families/p05_manhattan/p05_normals.h"
#include "experiments/families/p07_odufinder/p07_database.h"
#include "experiments/families/p07_odufinder/p07_family.h"
#include "experiments/families/p07_odufinder/p07_shelf.h"
#include "experiments/families/p09_milp_search/search_planning.h"
#include "experiments/families/p10_rgbd_mcl/p10_map.h"
#include "experiments/families/p10_rgbd_mcl/p10_rgbd_mcl.h"
#include "experiments/families/p14_gng/surface_reconstruction.h"
#include "experiments/families/p15_vosch/p15_families.h"
#include "experiments/families/render_check.h"
#include "experiments/families/sequence_odometry/sequence_odometry.h"
#include "experiments/runner/task_family.h"

namespace perceptbench::experiments {

void RegisterBuiltinFamilies(FamilyRegistry& registry) {
  registry.Add("classification",
               "object class from one view: CAD-trained methods, held-out instances, optional sensor noise",
               PlanClassification);
  // Paper p01 (Aldoma, Vincze, Rusu: CVFH + CRH, stable poses, hidden affordances): experiments/families/p01_cvfh/.
  registry.Add("p01_tabletop_recognition",
               "p01 Table I: rendered table-top scenes (Kinect noise), plane removal + Euclidean clusters, each "
               "recognised by a PoseEstimator (correct = model + MSSD <= 0.1 d), hidden 0-order affordances",
               PlanP01TabletopRecognition);
  registry.Add("p01_osd_segmentation",
               "p01 segmentation stage (plane + Euclidean clusters) on real mOSD Kinect scenes: precision/recall at "
               "IoU >= 0.5, over-/under-segmentation",
               PlanP01OsdSegmentation);
  registry.Add("p03_lidar_classification",
               "paper p03: 7-class LIDAR segments (HDL-64E street scans), field- or CAD-template-trained, 4-fold CV",
               PlanP03LidarClassification);
  // Paper p05 (Olufs and Vincze, Manhattan frame from normals): experiments/families/p05_manhattan/.
  registry.Add("p05_manhattan",
               "p05 Fig. 8: Manhattan-frame error vs hypotheses K for RANSAC, MSAC and the paper's variant on "
               "Kinect frames rendered along routes through procedural buildings, integral-image normals, seeds",
               PlanP05Manhattan);
  registry.Add("p05_normals",
               "p05 Fig. 3: integral-image vs kd-tree vs FALS normals of rendered Kinect frames against the exact "
               "normals: time, error on planar / edge / border pixels, label precision and recall",
               PlanP05Normals);
  // Paper p07 (ODUfinder, vocabulary tree + over-segmentation): experiments/families/p07_odufinder/.
  registry.Add("p07_retrieval",
               "p07 Tables II-III: kitchen table-top scenes (Kinect noise), plane + clusters projected to ROIs, each "
               "ROI crop queried by image retrievers (ODUfinder), views failed per scene, unknown flag, learning",
               PlanP07Retrieval);
  registry.Add("p07_database",
               "p07 Table I and Sec. VI: product databases rendered like catalogue photos, cv::SIFT, the vocabulary "
               "tree trained (k-means, index) and queried (SIFT, clustering, quantise, find), objects added without a "
               "rebuild vs with one",
               PlanP07Database);
  registry.Add("p07_shelf",
               "p07 Fig. 7: catalogue products on rendered shelves (neighbours beside the target, an occluding "
               "board), the whole image queried by ODUfinder variants: instance top-1/5/10, products in view found",
               PlanP07Shelf);
  // Paper p09 (time-limited object search, MILP.7, Alg. 1): experiments/families/p09_milp_search/.
  registry.Add("p09_milp_search",
               "p09: seeded grid worlds planned by search planners (MILP.7 on CBC / GLPK, [13], LP, Alg. 1, DP, "
               "greedy): solve time vs R_min, route maps, formulations, Alg. 1 under t_max",
               PlanP09MilpSearch);
  // Paper p10 (Fallon and Leonard, RGB-D MCL): experiments/families/p10_rgbd_mcl/.
  registry.Add("p10_rgbd_mcl",
               "a Localizer on Kinect RGB-D runs rendered along waypoint paths through one procedural building, "
               "simulated visual odometry with outages, the planes-only map: 2D RMS / max error vs the exact "
               "truth over seeds, time within, divergence, Table I beside the paper, claims",
               PlanP10RgbdMcl);
  registry.Add("p10_planar_map",
               "the planar map of Algorithms 1 and 2 from Kinect frames rendered along a mapping run (true "
               "poses): planes per frame and per submap, errors vs the true planes, clutter, bytes per m^2 "
               "beside an OctoMap of the same frames",
               PlanP10PlanarMap);
  // Paper p04 (edgelet constellations): experiments/families/p04_edgelets/.
  registry.Add("p04_edgelet_detection",
               "any ObjectDetector2d on seeded table-top images of textureless tools (hemisphere training views, "
               "distractors, occluders, camera noise): per-object VOC AP, FPPI vs detection rate, time per frame",
               PlanP04EdgeletDetection);
  registry.Add("p04_edgelet_timing",
               "p04_edgelets searched with per-call budgets: time and pairs to the first correct detection against "
               "the library size (Fig. 10), recall and precision of a clip against 1000 / f ms a frame (Figs. 6, 8)",
               PlanP04EdgeletTiming);
  registry.Add("p04_clusters",
               "depth background subtraction's clusters of a table-top frame (isolated, occluded, touching): VFH top-1 "
               "on the target's cluster and its mismatch vs p04_edgelets searched in the cluster boxes, both poses' "
               "errors (Fig. 14)",
               PlanP04Clusters);
  // Paper p14 (Mueller et al., modified GNG): experiments/families/p14_gng/.
  registry.Add("surface_reconstruction",
               "surface reconstruction of single partial views (Kinect noise, <= N points): method traces per "
               "epoch, network size, run time, ground truth vs the true mesh, pictures",
               PlanSurfaceReconstruction);
  // Issue 14's sanity experiment: experiments/families/sequence_odometry/.
  registry.Add("sequence_odometry",
               "an OdometryEstimator over Kinect RGB-D sequences rendered along routes through procedural "
               "buildings: ATE (SE(3)), RPE per frame and per second, time per frame, trajectory files and plots",
               PlanSequenceOdometry);
  // Issue 15's sanity experiment (textured products, the set-up of p07 / p11): experiments/families/image_retrieval/.
  registry.Add("image_retrieval",
               "object identification by image retrieval: textured products, database views vs query views "
               "under a camera-effects and lighting condition; top-1, top-k, mAP, time per query",
               PlanImageRetrieval);
  registry.Add("render_check",
               "renderer sanity: GL depth vs analytic ray casting over the procedural CAD library, and throughput",
               PlanRenderCheck);
  // Paper p15 (Kanezaki et al., VOSCH / ConVOSCH, LSM and SVM): experiments/families/p15_vosch/.
  registry.Add("p15_synthetic_noise",
               "p15 Fig. 4: 7 shapes x 7 colours, whole-shape clouds, 1 training example each, Gaussian noise "
               "sweep with/without random rotations",
               PlanP15SyntheticNoise);
  registry.Add("p15_turntable",
               "p15 Table II: object database on a turntable (15 deg steps, Kinect noise); training and "
               "leave-one-out accuracy",
               PlanP15Turntable);
  registry.Add("p15_novel_views",
               "p15 Table III: table-top scenes, 3 viewpoints, 5 conditions (texture, no texture, similar "
               "shapes, lighting, rotations); plane + cluster segmentation, classified by the database",
               PlanP15NovelViews);
  registry.Add("p15_descriptor_timing",
               "p15 Table I: descriptor time per point / per object (synthetic and turntable sets), "
               "classification time",
               PlanP15DescriptorTiming);
}

}  // namespace perceptbench::experiments
