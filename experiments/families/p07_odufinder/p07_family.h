// Task family "p07_retrieval" (paper p07, ODUfinder, Sec. IV-A and VII-C, Tables II and III): object
// recognition on a kitchen table from combined 2D-3D candidates ("Mode A"). The database is the
// image_retrieval family's (retrieval_family.h, TrainedRetrievers): procedurally textured products
// rendered from the database views, learnt once per experiment by every image retriever. A trial is
// one camera view of one scene: the products of the scene (plus objects the database does not hold,
// the paper's "unknown green coffee box") stand on a table (datasets/scenes/tabletop.h, upright, one
// seeded arrangement per scene, its cameras placed like a robot head), rendered with the Kinect model
// (renderers/sensors/kinect_model.h); the noisy cloud is segmented (methods/common/
// tabletop_segmentation.h, plane + Euclidean clusters), each cluster's pixels give its ROI (their
// bounding box, padded), the ROI crop of the RGB image is queried, and the cluster's truth is the
// majority object of the clean render's mask under its pixels.
//
// Per (view, method) row: the ROIs, how many got the right answer (a known object: its id as top-1
// and not flagged unknown; an unknown object: flagged unknown), and the view's verdict: it fails when
// any ROI is wrong or when no object was segmented (Table II's "#Failures"; the paper's rule for an
// empty view is not given, ours counts it as a failure). Learning (Table III): `learn` lists method
// labels whose copies add documents of every unknown object after training, with the tree unchanged,
// one copy per learning source: "in_hand" (label + "_learned": the object alone, upright, rendered at
// yaw steps; the clean variant) and "flagged_views" (label + "_learned_flagged": the ROI crops of the
// unknown object in the test views the plain method flagged unknown, the paper's variant, which then
// re-tests the very images it learnt: test contamination).
//
// Experiment keys (besides the common ones):
//   dataset: {kind: product_textures, categories: [...], instances_per_category: N}   the database
//   unknown_objects: {categories: [...], instances_per_category: N, seed: S}   not in the database;
//                    ids "unknown_<category>_<nn>"
//   database_views: a views block (spec_readers.h)      camera: {width, height}
//   database_frame_fill: 0 (cameras at database_views' radius) or the share of the image's shorter
//                    side each object's bounding sphere spans (retrieval_family.h, FramedPoses)
//   scenes: [{name, objects: [ids], cameras: n}, ...]    table: TabletopSceneParams keys (codec)
//   segmentation: TabletopSegmentationParams keys        roi_padding_px: 8
//   roi_extrinsic_error: {rotation_deg, translation_m}   (optional; beyond the paper) the clusters are
//                    projected into the image through a camera whose pose is off by this much (Mode A's
//                    Kinect-to-camera calibration error): per view a seeded rotation axis and translation
//                    direction, these magnitudes; the report then gives the ROIs' IoU with the truth box
//   learn: {methods: [labels], sources: [in_hand, flagged_views], views: {kind: yaw_ring, ...}}
//                    (optional; sources default [in_hand]; views are the in-hand renders)
//   methods: [{name, label, params}]                      image retrievers
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "datasets/scenes/tabletop.h"
#include "experiments/families/image_retrieval/retrieval_family.h"
#include "experiments/families/kit/row_schema.h"
#include "experiments/runner/task_family.h"
#include "methods/common/tabletop_segmentation.h"

namespace perceptbench::experiments::p07 {

struct KitchenScene {
  std::string name;                  // "scene_1": the group of its rows
  std::vector<std::string> objects;  // model ids: database products and unknown objects
  int cameras = 1;                   // views of the scene (Table II: 52 / 11 / 24 / 12)
};

/// Where a learned copy's documents of the unknown objects come from (Table III).
enum class LearnSource {
  kInHand,        // in-hand renders at learn_views (clean: no test image is learnt)
  kFlaggedViews,  // the test views' ROIs the plain method flagged unknown (the paper's; contaminated)
};

struct P07Params {
  retrieval::RetrievalParams db;  // library, database views, camera size, methods (query keys unused)
  textures::ProductLibrarySpec unknown_library;  // objects not in the database
  bool has_unknown = false;
  std::vector<KitchenScene> scenes;
  TabletopSceneParams table;                // table size and camera placement (num_cameras per scene)
  TabletopSegmentationParams segmentation;  // Mode A's plane + clusters (the paper delegates to its [8])
  // Pixels added on every side of a cluster's box: the Kinect's depth edges fall ~1-3 px inside the
  // object's silhouette, and SIFT needs a border (a choice, not from the paper).
  int roi_padding_px = 8;
  // roi_extrinsic_error: the calibration error between the depth and the colour camera (Mode A). The
  // paper's PR2 projects Kinect clusters into another camera; our views are one camera, so zero error
  // gives the clusters' own pixels.
  bool report_roi_iou = false;
  double roi_extrinsic_rotation_deg = 0.0;   // degrees about a seeded axis
  double roi_extrinsic_translation_m = 0.0;  // metres along a seeded direction
  std::vector<std::string> learn_methods;  // labels that get learned copies (Table III)
  std::vector<LearnSource> learn_sources;  // one copy per label and source, in this order
  ViewSamplingParams learn_views;          // the in-hand renders of each unknown object
};

/// The row label of `label`'s copy learnt from `source`: "<label>_learned" / "<label>_learned_flagged".
std::string LearnedLabel(const std::string& label, LearnSource source);

/// One learned copy: the plain method it copies and its documents' source.
struct LearnedCopy {
  size_t method = 0;  // index in db.methods
  LearnSource source = LearnSource::kInHand;
};

/// The learned copies in row order: per learn label, per source.
std::vector<LearnedCopy> LearnedCopies(const P07Params& p);

Status ReadP07Params(const ExperimentSpec& spec, const Registries& registries, P07Params* p);

/// {categories, instances_per_category, flavours_per_family, style (rich / minimal / dense artwork)} of a product library (the seed is the
/// caller's), validated.
Status ReadProductLibrary(const ConfigNode& node, textures::ProductLibrarySpec* spec);

/// The unknown objects' models, ids prefixed "unknown_" (none without unknown_objects).
Result<std::vector<CadModel>> MakeUnknownModels(const P07Params& p);

struct P07Rows {
  P07Rows();
  kit::RowSchema schema;
  kit::LabelField method_name, scene, view, outcomes, database_keypoints_by_category;
  kit::ValueField rois, rois_correct, rois_top1, unknown_rois, unknown_flagged, known_flagged_unknown, learnt_rois,
      learnt_named, segmented_objects, view_failed, database_keypoints, roi_iou_sum, rois_iou_50;
  kit::TimingField query;  // all ROIs of the view
};
const P07Rows& Rows();

/// The methods' labels as rows carry them: every methods entry, then LearnedCopies' labels.
std::vector<std::string> RowMethodLabels(const P07Params& p);

std::vector<std::string> P07MetricNames(const P07Params& p);
Status AggregateP07Rows(const std::vector<reports::ResultRow>& rows, const P07Params& p,
                        reports::ExperimentReport* report);

}  // namespace perceptbench::experiments::p07

namespace perceptbench::experiments {
Result<std::unique_ptr<PlannedExperiment>> PlanP07Retrieval(const ExperimentSpec& spec, const FamilyContext& context);
}
