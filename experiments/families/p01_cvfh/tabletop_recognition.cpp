#include "experiments/families/p01_cvfh/tabletop_recognition.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <numeric>
#include <optional>
#include <random>
#include <set>

#include "datasets/core/data_root.h"
#include "datasets/core/rng.h"
#include "datasets/mesh_io/mesh_loader.h"
#include "datasets/procedural/cad_library.h"
#include "datasets/scenes/tabletop.h"
#include "experiments/evaluators/proportion_intervals.h"
#include "experiments/evaluators/pose_metrics.h"
#include "experiments/evaluators/timing_stats.h"
#include "experiments/families/method_specs.h"
#include "experiments/families/spec_readers.h"
#include "methods/common/tabletop_segmentation.h"
#include "methods/p01_cvfh/affordances/affordances.h"
#include "methods/register_builtin.h"
#include "renderers/sensors/kinect_model.h"
#include "renderers/views/organized_cloud.h"
#include "renderers/views/view_sampling.h"
#include "reports/text_format.h"

namespace perceptbench::experiments {
namespace {

using reports::FormatFixedC;
using reports::ResultRow;
using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;
namespace aff = ::perceptbench::p01;  // stable planes and affordances (methods/p01_cvfh/affordances)

double MsSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

// Fraction of `points` (model frame, metres) that lie in front of the camera (z > 0) and project
// inside the image of K (pixel centres 0..width-1, 0..height-1), for the object at T_cam_obj
// (camera frame: x right, y down, z forward). 0 for an empty point set.
double InFrameFraction(const evaluators::ModelPoints& points, const Pose& T_cam_obj, const CameraIntrinsics& K) {
  if (points.empty()) return 0.0;
  size_t inside = 0;
  for (const auto& p : points) {
    const Eigen::Vector3d c = T_cam_obj * p;
    if (!(c.z() > 0.0)) continue;
    const Eigen::Vector2d uv = K.Project(c);
    inside += uv.x() >= -0.5 && uv.x() <= K.width - 0.5 && uv.y() >= -0.5 && uv.y() <= K.height - 0.5;
  }
  return static_cast<double>(inside) / points.size();
}


struct PaperColumn {
  std::string method;  // a method label
  std::string header;
  std::vector<int> per_scene;  // objects recognised per scene (paper Table I)
};

struct Params {
  // --- models ---
  std::string dataset_kind = "procedural";  // procedural | ycb
  std::vector<std::string> categories;      // procedural
  int variant = 0;                          // procedural variant of every category
  std::vector<std::string> ycb_objects;     // ycb: folder names under <data>/ycb
  std::string affordance_labels;            // path to the labels file ("" = none)
  // --- scenes ---
  std::vector<int> objects_per_scene;  // explicit list (Table I), or empty
  int scene_count = 0;                 // randomized: this many scenes ...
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
  double correct_mssd_fraction = 0.1;     // paper-style "correct pose": MSSD <= 0.1 x diameter
  double stable_pose_tolerance_deg = 15.0;  // RetrieveAffordances tolerance
  std::vector<MethodSpec> methods;
  std::string paper_table_title;
  std::vector<PaperColumn> paper_columns;
};

Status ReadParams(const ExperimentSpec& spec, const Registries& registries, Params* p) {
  const ConfigNode& root = spec.root;
  PB_ASSIGN_OR_RETURN(ConfigNode dataset, root.Child("dataset"));
  PB_RETURN_IF_ERROR(dataset.Read("kind", &p->dataset_kind));
  if (p->dataset_kind == "procedural") {
    PB_ASSIGN_OR_RETURN(ConfigNode categories, dataset.Child("categories"));
    PB_ASSIGN_OR_RETURN(p->categories, ReadCategories(categories));
    if (p->categories.size() < 2) return categories.Error("need at least two categories");
    PB_RETURN_IF_ERROR(dataset.Read("variant", &p->variant, 0, 999));
  } else if (p->dataset_kind == "ycb") {
    PB_ASSIGN_OR_RETURN(ConfigNode objects, dataset.Child("objects"));
    PB_ASSIGN_OR_RETURN(p->ycb_objects, objects.AsStringList());
    if (p->ycb_objects.size() < 2) return objects.Error("need at least two objects");
  } else {
    return dataset.Child("kind").value().Error("expected procedural or ycb, got '" + p->dataset_kind + "'");
  }
  if (auto labels = root.OptionalChild("affordance_labels")) {
    PB_ASSIGN_OR_RETURN(std::string rel, labels->AsString());
    fs::path path(rel);
    if (path.is_relative()) path = fs::path(spec.file).parent_path() / path;
    p->affordance_labels = path.string();
  }

  PB_ASSIGN_OR_RETURN(ConfigNode scenes, root.Child("scenes"));
  int modes = 0;
  if (auto list = scenes.OptionalChild("objects_per_scene")) {
    PB_ASSIGN_OR_RETURN(auto counts, list->AsDoubleList());
    for (double c : counts) {
      if (c < 1 || c > 30 || c != std::floor(c)) return list->Error("object counts must be integers in [1, 30]");
      p->objects_per_scene.push_back(static_cast<int>(c));
    }
    if (p->objects_per_scene.empty()) return list->Error("list at least one scene");
    ++modes;
  }
  if (scenes.Has("count")) {
    PB_RETURN_IF_ERROR(scenes.Read("count", &p->scene_count, 1, 100000));
    ++modes;
  }
  PB_RETURN_IF_ERROR(scenes.Read("min_objects", &p->min_objects, 1, 30));
  PB_RETURN_IF_ERROR(scenes.Read("max_objects", &p->max_objects, 1, 30));
  if (p->min_objects > p->max_objects) return scenes.Error("min_objects > max_objects");
  if (auto bins = scenes.OptionalChild("visible_fraction_bins")) {
    PB_ASSIGN_OR_RETURN(auto items, bins->Elements());
    for (const auto& item : items) {
      PB_ASSIGN_OR_RETURN(auto pair, item.AsDoubleList());
      if (pair.size() != 2 || !(pair[0] >= 0 && pair[0] < pair[1] && pair[1] <= 1)) {
        return item.Error("expected [low, high] with 0 <= low < high <= 1");
      }
      p->visible_bins.emplace_back(pair[0], pair[1]);
    }
    if (p->visible_bins.empty()) return bins->Error("list at least one bin");
    PB_RETURN_IF_ERROR(scenes.Read("scenes_per_bin", &p->scenes_per_bin, 1, 100000));
    if (p->scenes_per_bin < 1) return scenes.Error("visible_fraction_bins needs scenes_per_bin");
    ++modes;
  }
  if (modes != 1) return scenes.Error("give exactly one of objects_per_scene, count, visible_fraction_bins");
  PB_RETURN_IF_ERROR(scenes.Read("num_occluders", &p->scene.num_occluders, 0, 29));
  PB_RETURN_IF_ERROR(scenes.Read("occluder_max_gap_m", &p->scene.occluder_max_gap_m, 0.0, 2.0));
  PB_RETURN_IF_ERROR(scenes.Read("min_gap_m", &p->scene.min_gap_m, 0.0, 1.0));
  PB_RETURN_IF_ERROR(scenes.Read("upright", &p->scene.upright));
  PB_RETURN_IF_ERROR(scenes.Read("max_scene_attempts", &p->scene.max_scene_attempts, 1, 100000));
  PB_RETURN_IF_ERROR(scenes.Read("table_size_x_m", &p->scene.table_size_x_m, 0.1, 10.0));
  PB_RETURN_IF_ERROR(scenes.Read("table_size_y_m", &p->scene.table_size_y_m, 0.1, 10.0));
  PB_RETURN_IF_ERROR(scenes.Read("min_in_frame_fraction", &p->min_in_frame_fraction, 0.0, 1.0));
  PB_RETURN_IF_ERROR(scenes.Read("min_visible_px", &p->min_visible_px, -1, 10000000));
  PB_RETURN_IF_ERROR(scenes.Read("max_view_redraws", &p->max_view_redraws, 1, 100000));

  if (auto camera = root.OptionalChild("camera")) PB_RETURN_IF_ERROR(ReadCameraSize(*camera, &p->width, &p->height));
  if (auto noise = root.OptionalChild("noise")) {
    PB_RETURN_IF_ERROR(noise->Read("model", &p->noise));
    if (p->noise != "none" && p->noise != "kinect") {
      return noise->Child("model").value().Error("expected none or kinect, got '" + p->noise + "'");
    }
  }
  p->train_views.subdivision_level = 1;  // 42 views (paper Sec. IV-A)
  if (auto v = root.OptionalChild("train_views")) PB_RETURN_IF_ERROR(ReadViewSampling(*v, &p->train_views));
  if (auto seg = root.OptionalChild("segmentation")) {
    PB_RETURN_IF_ERROR(ReadTabletopSegmentationParams(*seg, &p->segmentation));
  }
  if (auto eval = root.OptionalChild("evaluation")) {
    PB_RETURN_IF_ERROR(eval->Read("correct_mssd_fraction", &p->correct_mssd_fraction, 1e-6, 10.0));
    PB_RETURN_IF_ERROR(eval->Read("stable_pose_tolerance_deg", &p->stable_pose_tolerance_deg, 0.0, 90.0));
  }
  PB_ASSIGN_OR_RETURN(ConfigNode methods, root.Child("methods"));
  PB_ASSIGN_OR_RETURN(p->methods, ReadMethodSpecs(methods, [&](const ConfigNode& item, MethodSpec* m) {
                        return CheckCreatable(registries.pose_estimators, *m, item);
                      }));
  if (auto table = root.OptionalChild("paper_table")) {
    PB_RETURN_IF_ERROR(table->Read("title", &p->paper_table_title));
    PB_ASSIGN_OR_RETURN(ConfigNode cols, table->Child("columns"));
    PB_ASSIGN_OR_RETURN(auto col_items, cols.Elements());
    for (const auto& c : col_items) {
      PaperColumn col;
      PB_ASSIGN_OR_RETURN(ConfigNode method, c.Child("method"));
      PB_ASSIGN_OR_RETURN(col.method, method.AsString());
      PB_RETURN_IF_ERROR(c.Read("header", &col.header));
      PB_ASSIGN_OR_RETURN(ConfigNode per_scene, c.Child("per_scene"));
      PB_ASSIGN_OR_RETURN(auto values, per_scene.AsDoubleList());
      for (double v : values) col.per_scene.push_back(static_cast<int>(v));
      bool known = false;
      for (const auto& m : p->methods) known = known || m.label == col.method;
      if (!known) return method.Error("not a method label of this experiment");
      p->paper_columns.push_back(std::move(col));
    }
  }
  if (!p->objects_per_scene.empty()) {
    const size_t models = p->dataset_kind == "ycb" ? p->ycb_objects.size() : p->categories.size();
    for (int n : p->objects_per_scene) {
      if (static_cast<size_t>(n) > models) return scenes.Error("a scene needs more objects than there are models");
    }
  }
  const size_t models = p->dataset_kind == "ycb" ? p->ycb_objects.size() : p->categories.size();
  if (static_cast<size_t>(p->max_objects) > models && p->scene_count > 0) {
    return scenes.Child("max_objects").value().Error("more objects per scene than models (each model appears once)");
  }
  if (p->min_visible_px < 0) p->min_visible_px = p->segmentation.min_cluster_points;
  p->scene.visibility_intrinsics = CameraIntrinsics::KinectV1(std::min(p->width, 320), std::min(p->height, 240));
  p->scene.num_cameras = 1;
  const Status valid_scene = p->scene.Validate();
  if (!valid_scene.ok()) return scenes.Error(valid_scene.message());
  return Status::Ok();
}

struct TrialPlan {
  std::string id;
  int num_objects = 0;
  int bin = -1;  // occlusion-sweep bin index, -1 otherwise
  int scene_index = 0;
};

// Per-model data prepared once: evaluation points, symmetries, diameter, affordance model.
struct PreparedModel {
  CadModel model;
  evaluators::ModelPoints points;
  evaluators::SymmetryTransforms syms;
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

class TabletopRecognition final : public PlannedExperiment {
 public:
  TabletopRecognition(std::shared_ptr<const Registries> methods, const ExperimentSpec& spec, Params params)
      : spec_(spec), params_(std::move(params)) {
    methods_ = std::move(methods);
    char id[96];
    if (!params_.objects_per_scene.empty()) {
      for (size_t s = 0; s < params_.objects_per_scene.size(); ++s) {
        std::snprintf(id, sizeof(id), "scene=%02zu", s + 1);
        trials_.push_back({id, params_.objects_per_scene[s], -1, static_cast<int>(s)});
      }
    } else if (params_.scene_count > 0) {
      for (int s = 0; s < params_.scene_count; ++s) {
        std::snprintf(id, sizeof(id), "scene=%03d", s + 1);
        Rng rng(StreamSeed(spec_.seed, id, "object_count"));
        std::uniform_int_distribution<int> count(params_.min_objects, params_.max_objects);
        trials_.push_back({id, count(rng), -1, s});
      }
    } else {
      for (size_t b = 0; b < params_.visible_bins.size(); ++b) {
        for (int s = 0; s < params_.scenes_per_bin; ++s) {
          std::snprintf(id, sizeof(id), "visib=%.2f-%.2f/scene=%03d", params_.visible_bins[b].first,
                        params_.visible_bins[b].second, s + 1);
          Rng rng(StreamSeed(spec_.seed, id, "object_count"));
          std::uniform_int_distribution<int> count(std::max(params_.min_objects, params_.scene.num_occluders + 1),
                                                   std::max(params_.max_objects, params_.scene.num_occluders + 1));
          trials_.push_back({id, count(rng), static_cast<int>(b), s});
        }
      }
    }
    for (const auto& t : trials_) ids_.push_back(t.id);
  }

  const std::vector<std::string>& TrialIds() const override { return ids_; }

  std::vector<ResultRow> RunTrial(size_t index, WorkerContext& context) const override {
    const TrialPlan& trial = trials_[index];
    auto failed = [&](const Status& s) {
      std::vector<ResultRow> rows;
      for (const auto& m : params_.methods) {
        ResultRow row;
        row.trial_id = trial.id;
        row.method = m.label;
        // Absent real data (YCB) skips the trial with the missing path; anything else fails it.
        row.status = s.code() == StatusCode::kNotFound ? reports::RowStatus::kSkipped : reports::RowStatus::kFailed;
        row.message = s.message();
        rows.push_back(row);
      }
      return rows;
    };
    const Status ready = EnsureTrained(context);
    if (!ready.ok()) return failed(ready);

    // ---- scene: which models, arrangement, camera ----
    std::vector<size_t> order(prepared_.size());
    std::iota(order.begin(), order.end(), size_t{0});
    Rng pick(StreamSeed(spec_.seed, trial.id, "models"));
    std::shuffle(order.begin(), order.end(), pick);
    std::vector<CadModel> models;
    for (int k = 0; k < trial.num_objects; ++k) models.push_back(prepared_[order[k]].model);
    TabletopSceneParams sp = params_.scene;
    if (trial.bin >= 0) {
      sp.target_visib_fract_min = params_.visible_bins[trial.bin].first;
      sp.target_visib_fract_max = params_.visible_bins[trial.bin].second;
      sp.num_occluders = std::max(1, std::min(sp.num_occluders, trial.num_objects - 1));
    } else {
      sp.num_occluders = std::min(sp.num_occluders, trial.num_objects - 1);
    }
    // ---- scene: compose, render (objects + table), sensor model; redraw until every object is in view ----
    auto renderer = context.GetRenderer();
    if (!renderer.ok()) return failed(renderer.status());
    const CadModel table = MakeTableModel(sp);
    const CameraIntrinsics K = CameraIntrinsics::KinectV1(params_.width, params_.height);
    RenderOptions options;
    options.normals = params_.noise == "kinect";
    options.mask = true;
    struct Draw {
      Scene scene;
      RenderedView view;
      std::vector<double> in_frame;  // per object (index k): fraction of model points inside the image
      std::vector<int> visible_px;   // per object: rendered (noisy) mask pixels
      std::vector<bool> in_view;     // per object: both thresholds met
      int num_in_view = -1;
    };
    std::optional<Draw> kept;
    Status last_error = Status::Ok();
    int draws = 0;
    double scene_ms = 0.0, render_ms = 0.0;
    for (int attempt = 0; attempt < params_.max_view_redraws; ++attempt) {
      ++draws;
      // The first draw uses the "scene" stream, redraw k the "scene#k" stream: a scene accepted at its
      // first draw does not depend on max_view_redraws.
      const std::string stream = attempt == 0 ? "scene" : "scene#" + std::to_string(attempt);
      auto t_scene = Clock::now();
      auto scene = MakeTabletopScene(models, sp, StreamSeed(spec_.seed, trial.id, stream));
      scene_ms += MsSince(t_scene);
      if (!scene.ok()) {
        // A draw of models that cannot be arranged (e.g. a large open box as the occluder of a
        // visibility bin): the next draw also reshuffles the models.
        last_error = scene.status();
        std::shuffle(order.begin(), order.end(), pick);
        models.clear();
        for (int k = 0; k < trial.num_objects; ++k) models.push_back(prepared_[order[k]].model);
        continue;
      }
      Draw d;
      const Pose T_cam_world = scene->T_world_cams[0].inverse();
      std::vector<RenderItem> items;
      for (const auto& o : scene->objects) {
        const PreparedModel* pm = Find(o.model_id);
        auto handle = context.UploadOnce(o.model_id, *pm->model.mesh);
        if (!handle.ok()) return failed(handle.status());
        items.push_back({*handle, o.T_world_obj, o.instance_id});
        d.in_frame.push_back(InFrameFraction(pm->points, T_cam_world * o.T_world_obj, K));
      }
      {
        auto handle = context.UploadOnce("p01_table", *table.mesh);
        if (!handle.ok()) return failed(handle.status());
        items.push_back({*handle, scene->supports[0].T_world_obj, scene->supports[0].instance_id});
      }
      auto t_render = Clock::now();
      auto view = (*renderer)->Render(K, scene->T_world_cams[0], items, options);
      if (!view.ok()) return failed(view.status());
      if (params_.noise == "kinect") {
        auto noisy = ApplyKinectNoise(*view, KinectNoiseParams{}, StreamSeed(spec_.seed, trial.id, "kinect_noise"));
        if (!noisy.ok()) return failed(noisy.status());
        view = std::move(noisy);
      }
      render_ms += MsSince(t_render);
      const int n_obj_draw = static_cast<int>(scene->objects.size());
      std::vector<int> px(n_obj_draw + 2, 0);
      for (const uint16_t id : view->mask.data) {
        if (id >= 1 && id <= n_obj_draw) ++px[id];
      }
      d.num_in_view = 0;
      for (int k = 0; k < n_obj_draw; ++k) {
        d.visible_px.push_back(px[scene->objects[k].instance_id]);
        const bool in = d.in_frame[k] >= params_.min_in_frame_fraction && d.visible_px[k] >= params_.min_visible_px &&
                        d.visible_px[k] > 0;
        d.in_view.push_back(in);
        d.num_in_view += in;
      }
      const bool all_in_view = d.num_in_view == n_obj_draw;
      if (!kept || d.num_in_view > kept->num_in_view) {
        d.scene = std::move(scene).value();
        d.view = std::move(view).value();
        kept = std::move(d);
      }
      if (all_in_view) break;
      // Some model draws cannot be arranged with all in view (e.g. a large open box as the occluder
      // hides a mug behind it): after every kReshuffleEvery rejected draws the models are reshuffled.
      constexpr int kReshuffleEvery = 8;
      if ((attempt + 1) % kReshuffleEvery == 0) {
        std::shuffle(order.begin(), order.end(), pick);
        models.clear();
        for (int k = 0; k < trial.num_objects; ++k) models.push_back(prepared_[order[k]].model);
      }
    }
    if (!kept) return failed(last_error);
    const Scene* scene = &kept->scene;
    const RenderedView* view = &kept->view;
    const Pose T_world_cam = scene->T_world_cams[0];
    auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZRGB>>();
    ToOrganizedCloud(*view, cloud.get());

    // ---- segmentation (Sec. IV-B) ----
    auto seg = SegmentTabletop(*cloud, params_.segmentation);
    if (!seg.ok()) return failed(seg.status());
    const Eigen::Vector3d up_true = T_world_cam.rotation().transpose() * Eigen::Vector3d::UnitZ();

    // Cluster -> ground-truth instance by the (noisy) mask: majority instance of its points.
    const int n_obj = static_cast<int>(scene->objects.size());
    // Points of each object available to the clustering: finite, between min_height_m and
    // max_height_m above the fitted plane (what SegmentTabletop clusters). Fewer than
    // min_cluster_points: the object cannot come out as a cluster ("not segmentable").
    std::vector<int> above_plane(n_obj + 2, 0);
    for (size_t i = 0; i < cloud->size(); ++i) {
      const uint16_t id = view->mask.data[i];
      if (id < 1 || id > n_obj) continue;
      const auto& pt = (*cloud)[i];
      if (!std::isfinite(pt.z)) continue;
      const double h = seg->normal.dot(Eigen::Vector3d(pt.x, pt.y, pt.z)) + seg->d;
      if (h > params_.segmentation.min_height_m && h <= params_.segmentation.max_height_m) ++above_plane[id];
    }
    std::vector<int> cluster_of(n_obj + 1, -1), cluster_hits(n_obj + 1, 0);
    std::vector<int> cluster_majority(seg->clusters.size(), 0);
    for (size_t c = 0; c < seg->clusters.size(); ++c) {
      std::map<int, int> counts;
      for (int i : seg->clusters[c]) {
        ++counts[view->mask.data[static_cast<size_t>(i)]];  // organized cloud index = row-major pixel
      }
      int best = 0, best_count = 0;
      for (const auto& [id, count] : counts) {
        if (count > best_count) {
          best = id;
          best_count = count;
        }
      }
      cluster_majority[c] = best;
      if (best >= 1 && best <= n_obj && best_count > cluster_hits[best]) {
        cluster_hits[best] = best_count;
        cluster_of[best] = static_cast<int>(c);
      }
    }

    // ---- recognition of every matched cluster, per method ----
    std::vector<ResultRow> rows;
    // The occlusion sweep scores only its target (object 0); other modes score every object.
    const int n_scored = trial.bin >= 0 ? 1 : n_obj;
    for (int k = 0; k < n_scored; ++k) {
      const ObjectInstance& inst = scene->objects[k];
      const PreparedModel& truth = *Find(inst.model_id);
      const Pose T_cam_obj_gt = T_world_cam.inverse() * inst.T_world_obj;
      const int c = cluster_of[inst.instance_id];
      Sample sample;
      if (c >= 0) {
        auto part = std::make_shared<pcl::PointCloud<pcl::PointXYZRGB>>();
        part->reserve(seg->clusters[c].size());
        for (int i : seg->clusters[c]) part->push_back((*cloud)[i]);
        part->width = part->size();
        part->height = 1;
        part->is_dense = true;
        char sid[160];
        std::snprintf(sid, sizeof(sid), "%s/cluster=%d", trial.id.c_str(), c);
        sample.id = sid;
        sample.cloud = part;
        sample.intrinsics = K;
        sample.T_world_sensor = T_world_cam;
        sample.ground_z_m = sp.table_height_m;
        sample.seed = StreamSeed(spec_.seed, sample.id, "method");
      }
      // Ground-truth stable pose and affordances (true pose, true table normal).
      aff::AffordanceRetrieval truth_aff;
      if (truth.has_affordances) {
        truth_aff = aff::RetrieveAffordances(truth.affordances, T_cam_obj_gt.rotation(), up_true,
                                             params_.stable_pose_tolerance_deg);
      }
      for (size_t m = 0; m < params_.methods.size(); ++m) {
        ResultRow row;
        char tid[160];
        std::snprintf(tid, sizeof(tid), "%s/object=%d", trial.id.c_str(), k + 1);
        row.trial_id = tid;
        row.method = params_.methods[m].label;
        row.labels["model"] = inst.model_id;
        row.labels["category"] = truth.model.category;
        row.labels["role"] = k == 0 ? "target" : "other";
        row.labels["scene"] = trial.id;
        if (trial.bin >= 0) {
          row.values["bin"] = trial.bin;
          row.values["visible_fraction_mid"] =
              0.5 * (params_.visible_bins[trial.bin].first + params_.visible_bins[trial.bin].second);
        }
        if (truth.has_affordances) row.labels["true_pose"] = truth_aff.pose_class.empty() ? "(none)" : truth_aff.pose_class;
        row.values["scene_objects"] = n_obj;
        row.values["visible_px"] = kept->visible_px[k];
        row.values["in_frame_fraction"] = kept->in_frame[k];
        row.values["in_view"] = kept->in_view[k] ? 1.0 : 0.0;
        row.values["scene_draws"] = draws;
        row.values["points_above_plane"] = above_plane[inst.instance_id];
        row.values["segmentable"] = above_plane[inst.instance_id] >= params_.segmentation.min_cluster_points ? 1.0 : 0.0;
        row.values["segmented"] = c >= 0 ? 1.0 : 0.0;
        row.values["clusters_in_scene"] = static_cast<double>(seg->clusters.size());
        row.timings_ms["scene.compose"] = scene_ms;
        row.timings_ms["scene.render"] = render_ms;
        row.timings_ms["stage.segmentation_plane"] = seg->plane_ms;
        row.timings_ms["stage.segmentation_cluster"] = seg->cluster_ms;
        if (c < 0) {
          row.values["correct"] = 0.0;
          row.values["model_correct"] = 0.0;
          row.values["topn_correct"] = 0.0;
          row.labels["predicted"] = "(not segmented)";
          rows.push_back(std::move(row));
          continue;
        }
        row.values["cluster_points"] = static_cast<double>(sample.cloud->size());
        row.values["cluster_purity"] = static_cast<double>(cluster_hits[inst.instance_id]) / sample.cloud->size();
        const auto t0 = Clock::now();
        const RecognitionResult result = trained_[m]->Recognize(sample);
        row.timings_ms["recognize"] = MsSince(t0);
        for (const auto& stage : result.times.stages) row.timings_ms["stage." + stage.stage] = stage.ms;
        if (!result.status.ok() || result.hypotheses.empty()) {
          row.status = reports::RowStatus::kOk;  // a method that finds nothing: a recognition failure
          row.message = result.status.ok() ? "no hypothesis" : result.status.message();
          row.values["correct"] = 0.0;
          row.values["model_correct"] = 0.0;
          row.values["topn_correct"] = 0.0;
          row.labels["predicted"] = "(none)";
          rows.push_back(std::move(row));
          continue;
        }
        auto mssd_frac = [&](const Hypothesis& h) {
          if (truth.spherical) return (h.T_cam_obj * truth.centre - T_cam_obj_gt * truth.centre).norm() / truth.diameter;
          return evaluators::Mssd(h.T_cam_obj, T_cam_obj_gt, truth.points, truth.syms) / truth.diameter;
        };
        const Hypothesis& best = result.hypotheses.front();
        const bool model_ok = best.model_id == inst.model_id;
        row.labels["predicted"] = best.model_id;
        row.values["model_correct"] = model_ok ? 1.0 : 0.0;
        row.values["hypotheses"] = static_cast<double>(result.hypotheses.size());
        bool correct = false;
        if (model_ok) {
          const double frac = mssd_frac(best);
          correct = frac <= params_.correct_mssd_fraction;
          row.values["mssd_over_diameter"] = frac;
          // Rotation error up to the model's symmetries: the smallest over the symmetry transforms.
          double re = truth.spherical ? 0.0 : 180.0;
          for (const auto& S : truth.syms) {
            re = std::min(re, evaluators::RotationErrorDeg(best.T_cam_obj.rotation(),
                                                           (T_cam_obj_gt * S).rotation()));
          }
          row.values["rot_err_deg"] = re;
          row.values["trans_err_mm"] = 1000.0 * evaluators::TranslationError(best.T_cam_obj, T_cam_obj_gt);
        }
        bool topn = false;
        for (const auto& h : result.hypotheses) {
          if (h.model_id == inst.model_id && mssd_frac(h) <= params_.correct_mssd_fraction) {
            topn = true;
            break;
          }
        }
        row.values["correct"] = correct ? 1.0 : 0.0;
        row.values["topn_correct"] = topn ? 1.0 : 0.0;
        // Hidden 0-order affordances of a correct recognition (Sec. IV-C): estimated pose + the
        // segmentation's plane normal vs the truth (true pose + true table normal).
        if (correct && truth.has_affordances) {
          const aff::AffordanceRetrieval est = aff::RetrieveAffordances(
              truth.affordances, best.T_cam_obj.rotation(), seg->normal, params_.stable_pose_tolerance_deg);
          row.labels["predicted_pose"] = est.pose_class.empty() ? "(none)" : est.pose_class;
          row.labels["usable"] = aff::JoinNames(est.usable);
          row.labels["hidden"] = aff::JoinNames(est.hidden);
          std::string hint;
          for (const auto& h : est.hints) {
            hint += (hint.empty() ? "" : "; ") + h.affordance + " -> " + h.target_pose_class + " (" +
                    FormatFixedC(h.rotation_deg, 0) + " deg)";
          }
          row.labels["hint"] = hint;
          row.values["stable_pose_correct"] = est.stable_plane == truth_aff.stable_plane ? 1.0 : 0.0;
          row.values["affordances_correct"] = (est.usable == truth_aff.usable && est.hidden == truth_aff.hidden) ? 1.0 : 0.0;
          for (const auto& a : truth.affordances.affordances) {
            const bool u_est = std::binary_search(est.usable.begin(), est.usable.end(), a);
            const bool u_true = std::binary_search(truth_aff.usable.begin(), truth_aff.usable.end(), a);
            row.values["aff." + a + "_correct"] = u_est == u_true ? 1.0 : 0.0;
            const bool pose_dep = std::binary_search(truth.affordances.pose_dependent.begin(),
                                                     truth.affordances.pose_dependent.end(), a);
            if (pose_dep) row.values["aff." + a + "_hidden_true"] = u_true ? 0.0 : 1.0;
          }
        }
        rows.push_back(std::move(row));
      }
    }
    (void)cluster_majority;
    return rows;
  }

  Status Aggregate(const std::vector<ResultRow>& rows, reports::ExperimentReport* report) const override {
    using reports::Direction;
    auto metric = [&](const std::string& name, double value, Direction d, bool timing = false,
                      std::vector<double> repeats = {}) {
      reports::Metric m;
      m.name = name;
      m.value = value;
      m.direction = d;
      m.is_timing = timing;
      m.repeats = std::move(repeats);
      report->metrics.push_back(m);
    };
    auto value = [](const ResultRow& r, const std::string& k, double def = 0.0) {
      auto it = r.values.find(k);
      return it == r.values.end() ? def : it->second;
    };
    reports::Table summary{"recognition", "Recognition with a correct pose (right model, MSSD <= " +
                                              FormatFixedC(params_.correct_mssd_fraction, 2) + " x diameter)",
                           {"method", "correct", "objects", "rate", "wilson95_low", "wilson95_high", "topn_rate",
                            "model_rate", "segmented_rate", "not_segmentable", "not_segmented", "not_in_view",
                            "median_rot_err_deg", "median_trans_err_mm", "median_recognize_ms"},
                           {}};
    reports::Table afford{"hidden_affordances",
                          "Hidden 0-order affordances of correctly recognised objects (fraction right)",
                          {"method", "correct_recognitions", "stable_pose_right", "all_affordances_right"},
                          {}};
    std::vector<std::string> vocab = aff::PaperAffordances();
    std::sort(vocab.begin(), vocab.end());
    for (const auto& a : vocab) afford.columns.push_back(a);
    reports::Table per_category{"per_category", "Recognition rate per object", {"method"}, {}};
    std::vector<std::string> cats;
    for (const auto& pm : prepared_) cats.push_back(pm.model.category);
    if (cats.empty()) {
      for (const auto& r : rows) {
        auto it = r.labels.find("category");
        if (it != r.labels.end() && std::find(cats.begin(), cats.end(), it->second) == cats.end()) cats.push_back(it->second);
      }
    }
    for (const auto& c : cats) per_category.columns.push_back(c);

    std::map<std::string, std::map<std::string, std::pair<int, int>>> per_scene;  // label -> scene -> (correct, n)
    reports::LineChartFigure sweep;
    sweep.id = "occlusion_sweep";
    sweep.title = "Recognition rate of the occluded target vs its visible fraction";
    sweep.x_label = "visible fraction of the target";
    sweep.y_label = "recognition rate (correct pose)";
    reports::Table sweep_table{"occlusion_sweep", "Target recognition rate per visible-fraction bin", {"bin"}, {}};

    std::map<std::string, int> not_segmentable_per_scene;  // scene -> in-view objects below min_cluster_points
    for (const auto& method : params_.methods) {
      int n = 0, correct = 0, topn = 0, model_ok = 0, segmented = 0, failed = 0;
      int not_in_view = 0, not_segmentable = 0;
      std::vector<double> rot, trans, rec_ms;
      std::map<std::string, std::vector<double>> stage_ms;
      int aff_n = 0, pose_right = 0, all_right = 0;
      std::map<std::string, std::pair<int, int>> aff_right;  // affordance -> (right, n)
      std::map<std::string, std::pair<int, int>> cat_rate;
      std::map<int, std::pair<int, int>> bin_rate;
      for (const auto& r : rows) {
        if (r.method != method.label) continue;
        if (r.status != reports::RowStatus::kOk) {
          failed += r.status == reports::RowStatus::kFailed;
          continue;
        }
        // Denominator: the objects in view of the camera (every object of an accepted draw). An
        // object out of view (only when no draw within max_view_redraws had all in view) is counted
        // apart; an in-view object with too few points above the plane to form a cluster is counted
        // in the denominator (a recognition failure) and also reported as not segmentable.
        if (value(r, "in_view", 1.0) < 0.5) {
          ++not_in_view;
          continue;
        }
        ++n;
        const bool ok = value(r, "correct") > 0.5;
        const bool segmentable = value(r, "segmentable", 1.0) > 0.5;
        not_segmentable += !segmentable;
        if (!segmentable && &method == &params_.methods.front() && r.labels.count("scene")) {
          ++not_segmentable_per_scene[r.labels.at("scene")];
        }
        correct += ok;
        topn += value(r, "topn_correct") > 0.5;
        model_ok += value(r, "model_correct") > 0.5;
        segmented += value(r, "segmented") > 0.5;
        if (ok) {
          rot.push_back(value(r, "rot_err_deg"));
          trans.push_back(value(r, "trans_err_mm"));
        }
        if (r.timings_ms.count("recognize")) rec_ms.push_back(r.timings_ms.at("recognize"));
        for (const auto& [stage, ms] : r.timings_ms) {
          if (stage.rfind("stage.", 0) == 0) stage_ms[stage.substr(6)].push_back(ms);
        }
        auto scene_it = r.labels.find("scene");
        if (scene_it != r.labels.end()) {
          auto& s = per_scene[method.label][scene_it->second];
          s.first += ok;
          s.second += 1;
        }
        auto cat_it = r.labels.find("category");
        if (cat_it != r.labels.end()) {
          cat_rate[cat_it->second].first += ok;
          cat_rate[cat_it->second].second += 1;
        }
        if (r.values.count("bin") && r.labels.count("role") && r.labels.at("role") == "target") {
          auto& b = bin_rate[static_cast<int>(r.values.at("bin"))];
          b.first += ok;
          b.second += 1;
        }
        if (r.values.count("stable_pose_correct")) {
          ++aff_n;
          pose_right += value(r, "stable_pose_correct") > 0.5;
          all_right += value(r, "affordances_correct") > 0.5;
          for (const auto& a : vocab) {
            const std::string key = "aff." + a + "_correct";
            if (!r.values.count(key)) continue;
            aff_right[a].first += r.values.at(key) > 0.5;
            aff_right[a].second += 1;
          }
        }
      }
      // Failed rows (scene composition or rendering failed) have no object count; they are reported
      // as a count and excluded from the rates.
      const std::string& L = method.label;
      const double rate = n > 0 ? static_cast<double>(correct) / n : 0.0;
      const auto ci = evaluators::WilsonInterval(correct, n);
      metric("recognition_rate/" + L, rate, Direction::kHigherIsBetter);
      metric("recognition_pct/" + L, 100.0 * rate, Direction::kHigherIsBetter);  // the paper's unit
      metric("recognition_ci95_low/" + L, ci.low, Direction::kHigherIsBetter);
      metric("recognition_ci95_high/" + L, ci.high, Direction::kHigherIsBetter);
      metric("correct_count/" + L, correct, Direction::kHigherIsBetter);
      metric("objects/" + L, n, Direction::kHigherIsBetter);
      metric("topn_rate/" + L, n ? static_cast<double>(topn) / n : 0.0, Direction::kHigherIsBetter);
      metric("segmented_rate/" + L, n ? static_cast<double>(segmented) / n : 0.0, Direction::kHigherIsBetter);
      metric("failed_rows/" + L, failed, Direction::kLowerIsBetter);
      metric("not_in_view/" + L, not_in_view, Direction::kLowerIsBetter);
      metric("not_segmentable/" + L, not_segmentable, Direction::kLowerIsBetter);
      metric("not_segmented/" + L, n - segmented, Direction::kLowerIsBetter);
      if (!rot.empty()) {
        metric("median_rot_err_deg/" + L, evaluators::Median(rot), Direction::kLowerIsBetter);
        metric("median_trans_err_mm/" + L, evaluators::Median(trans), Direction::kLowerIsBetter);
      }
      if (!rec_ms.empty()) metric("recognize_ms/" + L, evaluators::Median(rec_ms), Direction::kLowerIsBetter, true, rec_ms);
      if (aff_n > 0) {
        metric("stable_pose_accuracy/" + L, static_cast<double>(pose_right) / aff_n, Direction::kHigherIsBetter);
        metric("affordance_accuracy/" + L, static_cast<double>(all_right) / aff_n, Direction::kHigherIsBetter);
        metric("affordance_pct/" + L, 100.0 * all_right / aff_n, Direction::kHigherIsBetter);
      }
      summary.rows.push_back({L, std::to_string(correct), std::to_string(n), FormatFixedC(rate, 4), FormatFixedC(ci.low, 4),
                              FormatFixedC(ci.high, 4), FormatFixedC(n ? double(topn) / n : 0.0, 4),
                              FormatFixedC(n ? double(model_ok) / n : 0.0, 4), FormatFixedC(n ? double(segmented) / n : 0.0, 4),
                              std::to_string(not_segmentable), std::to_string(n - segmented),
                              std::to_string(not_in_view),
                              rot.empty() ? "" : FormatFixedC(evaluators::Median(rot), 2),
                              trans.empty() ? "" : FormatFixedC(evaluators::Median(trans), 2),
                              rec_ms.empty() ? "" : FormatFixedC(evaluators::Median(rec_ms), 1)});
      if (aff_n > 0) {
        std::vector<std::string> row = {L, std::to_string(aff_n), FormatFixedC(double(pose_right) / aff_n, 4),
                                        FormatFixedC(double(all_right) / aff_n, 4)};
        for (const auto& a : vocab) {
          auto it = aff_right.find(a);
          row.push_back(it == aff_right.end() || it->second.second == 0
                            ? ""
                            : FormatFixedC(double(it->second.first) / it->second.second, 4) + " (" +
                                  std::to_string(it->second.second) + ")");
        }
        afford.rows.push_back(std::move(row));
      }
      std::vector<std::string> cat_row = {L};
      for (const auto& c : cats) {
        auto it = cat_rate.find(c);
        cat_row.push_back(it == cat_rate.end() ? "" : std::to_string(it->second.first) + "/" + std::to_string(it->second.second));
      }
      per_category.rows.push_back(std::move(cat_row));
      reports::BarChartFigure bars;
      bars.id = "stage_ms_" + L;
      bars.title = "Time per segmented object, " + L + " (median, p90 whisker)";
      bars.value_label = "ms";
      for (const auto& [stage, v] : stage_ms) {
        bars.labels.push_back(stage);
        bars.values.push_back(evaluators::Median(v));
        bars.upper.push_back(evaluators::P90(v));
      }
      if (!bars.labels.empty()) report->bar_charts.push_back(std::move(bars));
      if (!params_.visible_bins.empty()) {
        reports::LineSeries series;
        series.name = L;
        for (size_t b = 0; b < params_.visible_bins.size(); ++b) {
          auto it = bin_rate.find(static_cast<int>(b));
          if (it == bin_rate.end() || it->second.second == 0) continue;
          const double x = 0.5 * (params_.visible_bins[b].first + params_.visible_bins[b].second);
          const double y = double(it->second.first) / it->second.second;
          series.x.push_back(x);
          series.y.push_back(y);
          char name[64];
          std::snprintf(name, sizeof(name), "target_rate_visib_%.2f/%s", x, L.c_str());
          metric(name, y, Direction::kHigherIsBetter);
        }
        sweep.series.push_back(std::move(series));
      }
      (void)bin_rate;
    }
    report->tables.push_back(std::move(summary));
    if (!afford.rows.empty()) report->tables.push_back(std::move(afford));
    report->tables.push_back(std::move(per_category));
    if (!params_.visible_bins.empty()) {
      for (const auto& m : params_.methods) sweep_table.columns.push_back(m.label);
      for (size_t b = 0; b < params_.visible_bins.size(); ++b) {
        std::vector<std::string> row = {FormatFixedC(params_.visible_bins[b].first, 2) + "-" +
                                        FormatFixedC(params_.visible_bins[b].second, 2)};
        const double x = 0.5 * (params_.visible_bins[b].first + params_.visible_bins[b].second);
        for (const auto& s : sweep.series) {
          std::string cell;
          for (size_t i = 0; i < s.x.size(); ++i) {
            if (std::abs(s.x[i] - x) < 1e-9) cell = FormatFixedC(s.y[i], 4);
          }
          row.push_back(cell);
        }
        sweep_table.rows.push_back(std::move(row));
      }
      report->tables.push_back(std::move(sweep_table));
      report->line_charts.push_back(std::move(sweep));
    }
    // ---- the paper's Table I layout: per scene, ours / paper / difference ----
    if (!params_.paper_columns.empty() && !params_.objects_per_scene.empty()) {
      reports::Table t{"table1", params_.paper_table_title.empty() ? "Table I" : params_.paper_table_title, {"scene"}, {}};
      for (const auto& col : params_.paper_columns) {
        t.columns.push_back(col.header + " ours");
        t.columns.push_back(col.header + " paper");
        t.columns.push_back(col.header + " diff");
      }
      // "ours" = correct / objects in view of that method's rows (all the scene's objects once every
      // object is in view); "paper" = the paper's count over its objects; the last two columns count
      // the in-view objects and, of those, the ones with too few points above the plane to be
      // segmented (they stay in the denominator as failures).
      t.columns.push_back("objects in view");
      t.columns.push_back("not segmentable");
      std::vector<int> ours_total(params_.paper_columns.size(), 0), paper_total(params_.paper_columns.size(), 0);
      std::vector<int> ours_n_total(params_.paper_columns.size(), 0);
      int objects_total = 0, in_view_total = 0, not_segmentable_total = 0;
      for (size_t s = 0; s < trials_.size(); ++s) {
        const int n = trials_[s].num_objects;
        objects_total += n;
        std::vector<std::string> row = {"Scene " + std::to_string(s + 1)};
        int in_view = 0;
        for (size_t c = 0; c < params_.paper_columns.size(); ++c) {
          const auto& col = params_.paper_columns[c];
          const auto& by_scene = per_scene[col.method];
          const auto it = by_scene.find(trials_[s].id);
          const int ours = it == by_scene.end() ? 0 : it->second.first;
          const int ours_n = it == by_scene.end() ? 0 : it->second.second;
          if (c == 0) in_view = ours_n;
          const int paper = s < col.per_scene.size() ? col.per_scene[s] : -1;
          ours_total[c] += ours;
          ours_n_total[c] += ours_n;
          paper_total[c] += std::max(0, paper);
          row.push_back(std::to_string(ours) + "/" + std::to_string(ours_n));
          row.push_back(paper >= 0 ? std::to_string(paper) + "/" + std::to_string(n) : "");
          row.push_back(paper >= 0 ? std::to_string(ours - paper) : "");
        }
        const auto ns = not_segmentable_per_scene.find(trials_[s].id);
        const int not_seg = ns == not_segmentable_per_scene.end() ? 0 : ns->second;
        in_view_total += in_view;
        not_segmentable_total += not_seg;
        row.push_back(std::to_string(in_view) + "/" + std::to_string(n));
        row.push_back(std::to_string(not_seg));
        t.rows.push_back(std::move(row));
      }
      std::vector<std::string> total = {"Total"}, pct = {"Percentage"};
      for (size_t c = 0; c < params_.paper_columns.size(); ++c) {
        total.push_back(std::to_string(ours_total[c]) + "/" + std::to_string(ours_n_total[c]));
        total.push_back(std::to_string(paper_total[c]) + "/" + std::to_string(objects_total));
        total.push_back(std::to_string(ours_total[c] - paper_total[c]));
        const double po = 100.0 * ours_total[c] / std::max(1, ours_n_total[c]);
        const double pp = 100.0 * paper_total[c] / std::max(1, objects_total);
        pct.push_back(FormatFixedC(po, 1) + " %");
        pct.push_back(FormatFixedC(pp, 1) + " %");
        pct.push_back(FormatFixedC(po - pp, 1));
      }
      total.push_back(std::to_string(in_view_total) + "/" + std::to_string(objects_total));
      total.push_back(std::to_string(not_segmentable_total));
      pct.push_back(FormatFixedC(100.0 * in_view_total / std::max(1, objects_total), 1) + " %");
      pct.push_back(FormatFixedC(100.0 * not_segmentable_total / std::max(1, in_view_total), 1) + " %");
      t.rows.push_back(std::move(total));
      t.rows.push_back(std::move(pct));
      report->tables.push_back(std::move(t));
    }
    return Status::Ok();
  }

 private:
  const PreparedModel* Find(const std::string& id) const {
    for (const auto& pm : prepared_) {
      if (pm.model.id == id) return &pm;
    }
    PB_CHECK(false) << "unknown model " << id;
    return nullptr;
  }

  Result<std::vector<CadModel>> LoadModels() const {
    std::vector<CadModel> models;
    if (params_.dataset_kind == "procedural") {
      for (const auto& c : params_.categories) {
        PB_ASSIGN_OR_RETURN(CadModel m, procedural::MakeCadModel(c, params_.variant, spec_.seed));
        models.push_back(std::move(m));
      }
      return models;
    }
    for (const auto& name : params_.ycb_objects) {
      auto path = FindDataPath("ycb/" + name + "/textured_simple_reoriented.obj");
      if (!path.ok()) return path.status();
      std::string id;
      for (char ch : name) {
        if (std::isupper(static_cast<unsigned char>(ch)) && !id.empty()) id += '_';
        id += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
      }
      PB_ASSIGN_OR_RETURN(CadModel m, LoadCadModel(*path, id, id));
      models.push_back(std::move(m));
    }
    return models;
  }

  // Prepares the models and trains every method once, on the first worker that needs it (it renders
  // the training views with that worker's context); the others wait. Depends only on the spec.
  Status EnsureTrained(WorkerContext& context) const {
    return train_once_.Run([&] { return Train(context); });
  }

  Status Train(WorkerContext& context) const {
    auto models = LoadModels();
    if (!models.ok()) return models.status();
    aff::AffordanceLabels labels;
    const bool with_labels = !params_.affordance_labels.empty();
    if (with_labels) {
      auto loaded = aff::LoadAffordanceLabels(params_.affordance_labels);
      if (!loaded.ok()) return loaded.status();
      labels = std::move(loaded).value();
    }
    for (auto& m : *models) {
      PreparedModel pm;
      pm.model = m;
      const auto& verts = m.mesh->vertices;
      const size_t stride = std::max<size_t>(1, verts.size() / 1500);
      for (size_t i = 0; i < verts.size(); i += stride) pm.points.push_back(verts[i].cast<double>());
      auto syms = evaluators::SymmetryTransformations(m.symmetries);
      if (!syms.ok()) return syms.status().WithContext(m.id);
      pm.syms = std::move(syms).value();
      for (size_t a = 0; a < m.symmetries.size() && !pm.spherical; ++a) {
        for (size_t b = a + 1; b < m.symmetries.size() && !pm.spherical; ++b) {
          const Symmetry& sa = m.symmetries[a];
          const Symmetry& sb = m.symmetries[b];
          if (sa.kind != Symmetry::Kind::kContinuous || sb.kind != Symmetry::Kind::kContinuous) continue;
          const bool crossing = sa.axis.normalized().cross(sb.axis.normalized()).norm() > 1e-3;
          // Both axes pass through sa.offset: sb's axis line contains sa.offset.
          const Eigen::Vector3d d = sa.offset - sb.offset;
          const bool common_point = (d - d.dot(sb.axis.normalized()) * sb.axis.normalized()).norm() < 1e-6;
          if (crossing && common_point) {
            pm.spherical = true;
            pm.centre = sa.offset;
          }
        }
      }
      pm.diameter = m.mesh->Diameter();
      if (with_labels) {
        const aff::ModelAffordanceLabels* l = labels.Find(m);
        if (l != nullptr) {
          auto am = aff::BuildAffordanceModel(m, *l);
          if (!am.ok()) return am.status();
          pm.affordances = std::move(am).value();
          pm.has_affordances = true;
        }
      }
      prepared_.push_back(std::move(pm));
    }
    // Training views: noise-free CAD renders from the view sphere (paper Sec. IV-A: 42 views).
    auto poses = SampleViews(params_.train_views);
    if (!poses.ok()) return poses.status();
    PoseTrainingSet training;
    const CameraIntrinsics K = CameraIntrinsics::KinectV1(params_.width, params_.height);
    RenderOptions options;
    options.mask = false;
    for (const auto& pm : prepared_) {
      training.models.push_back(pm.model);
      for (size_t k = 0; k < poses->size(); ++k) {
        auto view = context.RenderCached(pm.model.id, *pm.model.mesh, K, (*poses)[k], options);
        if (!view.ok()) return view.status();
        auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZRGB>>();
        ToOrganizedCloud(*view, cloud.get());
        TrainingView tv;
        tv.model_id = pm.model.id;
        char id[160];
        std::snprintf(id, sizeof(id), "%s/view_%03zu", pm.model.id.c_str(), k);
        tv.view.id = id;
        tv.view.cloud = cloud;
        tv.view.intrinsics = K;
        tv.view.seed = StreamSeed(spec_.seed, id, "method");
        tv.T_cam_obj = (*poses)[k].inverse();
        training.views.push_back(std::move(tv));
      }
    }
    PB_ASSIGN_OR_RETURN(trained_, CreateAndTrain(methods_->pose_estimators, params_.methods, training));
    return Status::Ok();
  }

  ExperimentSpec spec_;
  Params params_;
  std::shared_ptr<const Registries> methods_;  // the run's method registries
  std::vector<TrialPlan> trials_;
  std::vector<std::string> ids_;
  RunOnce train_once_;
  mutable std::vector<PreparedModel> prepared_;
  mutable std::vector<std::unique_ptr<PoseEstimator>> trained_;
};

}  // namespace

Result<std::unique_ptr<PlannedExperiment>> PlanP01TabletopRecognition(const ExperimentSpec& spec,
                                                                      const FamilyContext& context) {
  const Registries& registries = *context.methods;
  Params params;
  PB_RETURN_IF_ERROR(ReadParams(spec, registries, &params));
  return std::unique_ptr<PlannedExperiment>(new TabletopRecognition(context.methods, spec, std::move(params)));
}

}  // namespace perceptbench::experiments
