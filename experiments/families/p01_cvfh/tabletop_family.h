// Internals of the "p01_tabletop_recognition" family (tabletop_recognition.h): its params, trial
// plan, prepared models, scene drawing, row schema, recognition of one scene and aggregation, shared
// by the planner (tabletop_recognition.cpp), the params reader (tabletop_params.cpp), the models and
// training views (tabletop_models.cpp), the scene (tabletop_scene.cpp), the recognition of one scene
// (tabletop_scoring.cpp), the rows (tabletop_rows.cpp) and the report (tabletop_aggregate.cpp).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "datasets/bop/bop_reader.h"
#include "datasets/mesh_folder/mesh_folder.h"
#include "datasets/scenes/tabletop.h"
#include "experiments/evaluators/pose_metrics.h"
#include "experiments/families/kit/row_schema.h"
#include "experiments/families/method_specs.h"
#include "experiments/runner/worker_context.h"
#include "experiments/spec/experiment_spec.h"
#include "methods/api/pose_estimator.h"
#include "methods/common/tabletop_segmentation.h"
#include "methods/p01_cvfh/affordances/affordances.h"
#include "renderers/views/view_sampling.h"

namespace perceptbench {
struct Registries;
}

namespace perceptbench::experiments::p01 {

namespace aff = ::perceptbench::p01;  // stable planes and affordances (methods/p01_cvfh/affordances)

/// The paper table (paper.tables) this family lays out next to ours: objects recognised per scene.
inline constexpr const char* kPaperTableId = "table1";

/// One method's column of the paper's Table I (paper.tables entry `table1`, column key = method label).
struct PaperColumn {
  std::string method;  // a method label
  std::string header;
  std::vector<int> per_scene;  // objects recognised per scene (paper Table I)
};

/// One image of a BOP data set that a trial scores.
struct BopFrameRef {
  int scene_id = 0;
  int im_id = 0;
  int objects = 0;  // ground-truth instances of the model set in the image
};

/// Dataset kind "bop" (tabletop_bop.cpp): a BOP data set on disk, read through datasets/bop. The
/// models are the data set's (metres, models_info.json symmetries), every selected image is a trial
/// and its scene_gt.json instances are the objects; the image's own depth is the sensor data.
struct BopSource {
  BopReader reader;                      // <path> and its split
  std::vector<int> obj_ids;              // the model set, ascending (default: all of models_info.json)
  std::map<int, BopModelInfo> infos;     // models_info.json (metres)
  std::map<int, BopScene> scenes;        // parsed scene files of the selected scenes, by scene id
  std::vector<BopFrameRef> frames;       // the trials, in plan order (scene id, then image id)
  CameraIntrinsics camera;               // camera.json, else the first frame's: the training renders
};

struct TabletopParams {
  // --- models ---
  std::string dataset_kind = "procedural";  // procedural | ycb | mesh_folder | bop
  std::vector<std::string> categories;      // procedural
  int variant = 0;                          // procedural variant of every category
  std::vector<std::string> ycb_objects;     // ycb: folder names under <data>/ycb
  std::shared_ptr<const MeshFolder> folder;  // mesh_folder: the user's models, every one in the model set
  std::string affordance_labels;            // path to the labels file ("" = none)
  BopSource bop;                            // bop
  // --- scenes ---
  std::vector<int> objects_per_scene;    // explicit list (Table I), or empty
  int scene_count = 0;                   // randomized: this many scenes ...
  int min_objects = 2, max_objects = 6;  // ... with a uniform object count in [min, max]
  std::vector<std::pair<double, double>> visible_bins;  // occlusion sweep of the target (object 0)
  int scenes_per_bin = 0;
  TabletopSceneParams scene;
  // Scene acceptance: the paper's Table I scenes hold only objects the camera sees, so a draw is kept
  // only when every object is in view of camera 0: at least min_in_frame_fraction of its model points
  // (sampled mesh vertices) project inside the image in front of the camera, and its rendered mask
  // (after occlusion and sensor noise) has at least min_visible_px pixels. Otherwise the scene is
  // redrawn (next "scene#k" stream), up to max_view_redraws draws; if none passes, the draw with the
  // most objects in view is kept and the others are reported as not in view (outside the denominator).
  double min_in_frame_fraction = 1.0;  // 1 = the whole object inside the image (no paper value)
  int min_visible_px = -1;             // pixels; -1 = segmentation.min_cluster_points
  int max_view_redraws = 40;           // draws per trial (not in the paper: a composition budget)
  // --- sensing ---
  int width = 640, height = 480;
  std::string noise = "kinect";  // none | kinect
  ViewSamplingParams train_views;
  // --- pipeline and evaluation ---
  TabletopSegmentationParams segmentation;
  // Scores (issue 19 point 2; all need the right model): strict = MSSD <= correct_mssd_fraction x
  // diameter (BOP19 MSSD); visual = a pose a visual check accepts: BOP18's VSD test (Hodan et al., ECCV
  // 2018, Sec. 2.4: e_VSD < vsd_threshold at misalignment tolerance vsd_tau_m and visibility tolerance
  // vsd_delta_m, step cost) on the scene's depth AND MSSD <= visual_mssd_fraction x diameter; top-N = a
  // strict-correct pose among the N hypotheses (the paper: post-processing "is always able to retrieve
  // the good match if available").
  double correct_mssd_fraction = 0.1;   // strict "correct pose": MSSD <= 0.1 x diameter
  double visual_mssd_fraction = 0.2;    // visual: MSSD <= 0.2 x diameter (issue 19)
  double vsd_tau_m = 0.020;             // BOP18: tau = 20 mm
  double vsd_delta_m = 0.015;           // BOP18/19: delta = 15 mm
  double vsd_threshold = 0.3;           // BOP18: e_VSD < 0.3
  // Symmetries the poses are scored under: "geometric" (the shape's: the declared ones plus the half and
  // quarter turns about the bounding-box axes that map the mesh's vertices onto its vertices; the book is
  // a box) for shape-only methods, which cannot tell appearance apart; "appearance" (the declared
  // CadModel::symmetries: the book only its cover-swapping half turn) for RGB methods. Every method of
  // this family reads depth only, so the default is geometric.
  std::string scoring_symmetries = "geometric";
  double stable_pose_tolerance_deg = 15.0;  // RetrieveAffordances tolerance
  std::vector<MethodSpec> methods;
  std::string paper_table_title;
  std::vector<PaperColumn> paper_columns;
};

/// Dataset kind bop (tabletop_bop.cpp): reads the `dataset` block (path, split, objects, scene_ids,
/// image_step, max_images_per_scene), opens the data set and lists the trials' frames. Errors name
/// file:line:col of the key, or the data set's file.
Status ReadBopDataset(const ConfigNode& dataset, TabletopParams* p);
/// The optional `scenes` block of a bop experiment (min_in_frame_fraction, min_visible_px only) and the
/// keys a bop experiment cannot have (camera, noise other than none, affordance_labels).
Status ReadBopScenes(const ConfigNode& root, TabletopParams* p);
/// The model set of a bop experiment (datasets/bop/bop_models.h).
Result<std::vector<CadModel>> LoadBopModelSet(const TabletopParams& p);

/// Reads and validates the family's keys and the paper's Table I (paper.tables); every method is
/// created once so a bad name or param fails before any work. Errors name file:line:col.
Status ReadTabletopParams(const ExperimentSpec& spec, const Registries& registries, TabletopParams* p);

/// One trial: a scene.
struct TrialPlan {
  std::string id;
  int num_objects = 0;
  int bin = -1;  // occlusion-sweep bin index, -1 otherwise
  int scene_index = 0;
};

/// The trials in plan order: the listed scenes, the randomized scenes, or the sweep's bins x scenes.
std::vector<TrialPlan> PlanTrials(const TabletopParams& p, uint64_t seed);

/// Per-model data prepared once: evaluation points, symmetries, diameter, affordance model.
struct PreparedModel {
  CadModel model;
  evaluators::ModelPoints points;
  std::vector<Symmetry> scoring_symmetries;  // TabletopParams::scoring_symmetries of the model
  evaluators::SymmetryTransforms syms;       // their transforms (evaluators::SymmetryTransformations)
  // A model with two continuous symmetries about non-parallel axes through one point (the ball) is
  // symmetric under every rotation about that point. evaluators::SymmetryTransformations lists the
  // rotations about each axis separately (not their compositions), which misses most of SO(3), so
  // such a model is scored in closed form: MSSD = distance between the estimated and the true
  // position of the centre, rotation error 0 (every rotation is a symmetry).
  bool spherical = false;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // model frame, metres
  double diameter = 0.0;
  bool has_affordances = false;
  aff::AffordanceModel affordances;
};

/// The model's geometric symmetries: its declared ones plus every half turn about a bounding-box axis
/// (through the box centre) and, where the two other sides are equal, the quarter turns, kept when the
/// symmetries so far do not imply them and they map every mesh vertex to within 10 um of a mesh vertex
/// (a conservative test: a shape symmetry that the tessellation does not share is missed, never the
/// converse).
std::vector<Symmetry> GeometricSymmetries(const CadModel& model);

/// Loads the model set (procedural, YCB or mesh folder) and prepares every model. NotFound when the YCB
/// data is absent (no data root or no <data root>/ycb); IoError naming the file when an object's mesh is
/// missing from a YCB folder that exists.
Result<std::vector<PreparedModel>> PrepareModels(const TabletopParams& p, uint64_t seed);

/// The methods' training set: noise-free CAD renders from the view sphere (paper Sec. IV-A: 42 views).
Result<PoseTrainingSet> RenderTrainingSet(const std::vector<PreparedModel>& models, const TabletopParams& p,
                                          uint64_t seed, WorkerContext& context);

/// MSSD (evaluators::Mssd over the model's symmetry transforms; closed form for a spherical model) of
/// the estimate against the true pose (both camera <- model, metres), over the model's diameter: the
/// number a recognition is judged by (correct when <= TabletopParams::correct_mssd_fraction).
double MssdOverDiameter(const PreparedModel& m, const Pose& T_est, const Pose& T_true);

/// The prepared model `id` (a programmer error when absent).
const PreparedModel& FindModel(const std::vector<PreparedModel>& models, const std::string& id);

/// The accepted draw of one trial's scene: composed, rendered with the sensor model, objects in view.
struct SceneDraw {
  TabletopSceneParams params;  // the trial's scene params (occluders, visibility bin)
  Scene scene;
  RenderedView view;             // camera 0, with the sensor model applied
  std::vector<double> in_frame;  // per object (index k): fraction of model points inside the image
  std::vector<int> visible_px;   // per object: rendered (noisy) mask pixels
  std::vector<bool> in_view;     // per object: both thresholds met
  int num_in_view = -1;
  int draws = 0;                                // draws made until this one was accepted
  double scene_ms = 0.0, render_ms = 0.0;       // wall time of all draws' composition and rendering
  std::string composition_note;  // set when the scene holds fewer objects than the trial drew (DrawScene)
};

/// What every trial reads: the params, the prepared models and the trained methods.
struct TrialInputs {
  const TabletopParams* params;
  const std::vector<PreparedModel>* models;
  const std::vector<std::unique_ptr<PoseEstimator>>* methods;  // trained, in params->methods order
  uint64_t seed;                                               // the experiment seed
};

/// Composes, renders and redraws the trial's scene until every object is in view (TabletopParams). When
/// no draw of the trial's objects can be arranged on the table at all, the scene is drawn with one
/// object fewer (down to 2, or 1 without occluder and bin), and composition_note says so.
Status DrawScene(const TrialPlan& trial, const TrialInputs& in, WorkerContext& context, SceneDraw* out);

/// The trial's BOP image as a draw (tabletop_bop.cpp): depth and rgb as the data set holds them, the
/// ground-truth instances of the model set as objects 1..n (instance id = position + 1), the mask from
/// mask_visib/ (else rendered from the ground-truth poses), and the in-view data (MeasureInView).
Status ReadBopFrame(const TrialPlan& trial, const TrialInputs& in, WorkerContext& context, SceneDraw* out);

/// The per-object view data of a draw whose scene, camera pose and view (intrinsics, mask) are set:
/// in_frame, visible_px, in_view and num_in_view (TabletopParams: scene acceptance).
void MeasureInView(const TrialInputs& in, SceneDraw* d);

/// The camera of the training renders: the BOP data set's, else Kinect v1 at camera.width x height.
CameraIntrinsics TrainingCamera(const TabletopParams& p);

/// e_VSD (experiments/evaluators/vsd.h, step cost, TabletopParams' vsd_tau_m and vsd_delta_m in
/// metres) of the estimate against the truth (camera <- model) on the draw's depth: the model rendered
/// alone at both poses with the draw's intrinsics (tabletop_vsd.cpp).
Result<double> VsdError(const PreparedModel& m, const Pose& T_est, const Pose& T_true, const SceneDraw& draw,
                        const TabletopParams& p, WorkerContext& context);

/// Segments the accepted draw (Sec. IV-B) and recognises every scored object with every method: one
/// row per (object, method). An error when the segmentation or a VSD render fails.
Result<std::vector<reports::ResultRow>> RecognizeScene(const TrialPlan& trial, const TrialInputs& in,
                                                       const SceneDraw& draw, WorkerContext& context);

/// One method's estimate of one scored object, as the trial's picture draws it.
struct DrawnEstimate {
  int k = 0;                 // the object's index in the scene
  bool has_estimate = false; // the method returned a hypothesis for the object's cluster
  std::string model_id;      // the best hypothesis's model
  Pose T_cam_obj = Pose::Identity();
  bool correct = false;      // the row's `correct` (strict score)
};

/// The trial's picture of one method (tabletop_pictures.cpp): the scene (RGB, else shaded depth) with
/// each estimated model's silhouette at its estimated pose (the draw's intrinsics) tinted and outlined
/// green when correct, red when not, and each object without an estimate outlined yellow; written as
/// the artifact "<method label>.png" with its thumbnail. Returns the picture's path.
Result<std::string> WriteRecognitionPicture(const std::string& method_label, const std::vector<DrawnEstimate>& drawn,
                                            const SceneDraw& draw, const TrialInputs& in, WorkerContext& context);
/// The gallery of the rows' pictures: one item per (scene, method), worst first = most objects whose
/// `correct` is 0.
void AddRecognitionGallery(const std::vector<reports::ResultRow>& rows, reports::ExperimentReport* report);

/// Every column of the family's rows.
struct TabletopRows {
  TabletopRows();
  kit::RowSchema schema;
  // Labels: the object, the scene, the prediction and the affordances (Sec. IV-C).
  kit::LabelField model, category, role, scene, true_pose, predicted, predicted_pose, usable, hidden, hint;
  kit::LabelField picture;  // artifact: the scene with the method's estimates drawn (tabletop_pictures.cpp)
  // The scene and the object's view.
  kit::ValueField bin, visible_fraction_mid, scene_objects, visible_px, in_frame_fraction, in_view, scene_draws;
  // Segmentation.
  kit::ValueField points_above_plane, segmentable, segmented, clusters_in_scene, cluster_points, cluster_purity;
  // Recognition.
  kit::ValueField correct, model_correct, visual_correct, topn_correct, hypotheses, mssd_over_diameter, vsd,
      rot_err_deg, trans_err_mm;
  // The method's ICP runs over all its hypotheses (hypothesis attributes icp_runs, icp_runs_converged,
  // icp_runs_iterations; methods without them leave these unset).
  kit::ValueField icp_runs, icp_runs_converged, icp_runs_iterations;
  // Affordances of a correct recognition.
  kit::ValueField stable_pose_correct, affordances_correct;
  kit::KeyedField<kit::ValueField> aff_correct;      // "aff.<affordance>_correct"
  kit::KeyedField<kit::ValueField> aff_hidden_true;  // "aff.<affordance>_hidden_true"
  kit::TimingField scene_compose, scene_render, recognize, segmentation_plane, segmentation_cluster;
  kit::KeyedField<kit::TimingField> stage;  // "stage.<name>": the segmentation's and the method's stages

  kit::ValueField AffCorrect(const std::string& affordance) const;
  kit::ValueField AffHiddenTrue(const std::string& affordance) const;
};

/// The family's row fields (built once).
const TabletopRows& Rows();

/// What the report is built from besides the rows.
struct TabletopReportInput {
  const TabletopParams* params;
  const std::vector<TrialPlan>* trials;
  std::vector<std::string> categories;  // per-category columns (model order); empty = as the rows give them
};

/// Metrics, the recognition / affordance / per-category tables, stage times, the occlusion sweep and
/// the paper's Table I layout.
/// Every metric name AggregateTabletopRows reports (PlannedExperiment::MetricNames).
std::vector<std::string> TabletopMetricNames(const TabletopParams& p);

Status AggregateTabletopRows(const std::vector<reports::ResultRow>& rows, const TabletopReportInput& in,
                             reports::ExperimentReport* report);

}  // namespace perceptbench::experiments::p01
