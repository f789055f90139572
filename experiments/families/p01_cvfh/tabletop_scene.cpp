// The scene of one "p01_tabletop_recognition" trial: which models, their arrangement on the table
// (datasets/scenes/tabletop), the render of camera 0 with the sensor model, and the redraws until
// every object is in view (TabletopParams: scene acceptance).
#include <algorithm>
#include <chrono>
#include <numeric>
#include <optional>
#include <random>

#include "datasets/core/rng.h"
#include "experiments/families/p01_cvfh/tabletop_family.h"
#include "renderers/sensors/kinect_model.h"

namespace perceptbench::experiments::p01 {
namespace {

using Clock = std::chrono::steady_clock;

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

/// The trial's scene params for `num_objects` objects: the sweep's visibility bin and at most one
/// occluder fewer than objects.
TabletopSceneParams SceneParamsFor(const TrialPlan& trial, const TabletopParams& p, int num_objects) {
  TabletopSceneParams sp = p.scene;
  if (trial.bin >= 0) {
    sp.target_visib_fract_min = p.visible_bins[trial.bin].first;
    sp.target_visib_fract_max = p.visible_bins[trial.bin].second;
    sp.num_occluders = std::max(1, std::min(sp.num_occluders, num_objects - 1));
  } else {
    sp.num_occluders = std::min(sp.num_occluders, num_objects - 1);
  }
  return sp;
}

/// The trial's models: a seeded shuffle of the model set, the first `count` of it.
class ModelDraw {
 public:
  ModelDraw(const TrialPlan& trial, const TrialInputs& in, int count, const std::string& stream)
      : count_(count), in_(in), order_(in.models->size()), pick_(StreamSeed(in.seed, trial.id, stream)) {
    std::iota(order_.begin(), order_.end(), size_t{0});
    Reshuffle();
  }
  /// A new shuffle of the models (a draw that cannot be arranged, or keeps objects out of view).
  void Reshuffle() {
    std::shuffle(order_.begin(), order_.end(), pick_);
    models_.clear();
    for (int k = 0; k < count_; ++k) models_.push_back((*in_.models)[order_[k]].model);
  }
  const std::vector<CadModel>& models() const { return models_; }

 private:
  int count_;
  const TrialInputs& in_;
  std::vector<size_t> order_;
  Rng pick_;
  std::vector<CadModel> models_;
};

/// What one draw renders with: the renderer, the table, the camera and the render options.
struct DrawSetup {
  Renderer* renderer;
  CadModel table;
  CameraIntrinsics K;
  RenderOptions options;
};

/// Renders `scene` (objects + table) from camera 0 with the sensor model and fills the draw's
/// per-object view data (MeasureInView). Adds the render time.
Status RenderDraw(const TrialPlan& trial, const TrialInputs& in, const DrawSetup& setup, WorkerContext& context,
                  Scene scene, SceneDraw* d) {
  const TabletopParams& p = *in.params;
  std::vector<RenderItem> items;
  for (const auto& o : scene.objects) {
    const PreparedModel& pm = FindModel(*in.models, o.model_id);
    PB_ASSIGN_OR_RETURN(MeshHandle handle, context.UploadOnce(o.model_id, *pm.model.mesh));
    items.push_back({handle, o.T_world_obj, o.instance_id});
  }
  PB_ASSIGN_OR_RETURN(MeshHandle table, context.UploadOnce("p01_table", *setup.table.mesh));
  items.push_back({table, scene.supports[0].T_world_obj, scene.supports[0].instance_id});
  const auto t_render = Clock::now();
  PB_ASSIGN_OR_RETURN(d->view, setup.renderer->Render(setup.K, scene.T_world_cams[0], items, setup.options));
  if (p.noise == "kinect") {
    PB_ASSIGN_OR_RETURN(d->view, ApplyKinectNoise(d->view, KinectNoiseParams{},
                                                  StreamSeed(in.seed, trial.id, "kinect_noise")));
  }
  d->render_ms += MsSince(t_render);
  d->scene = std::move(scene);
  MeasureInView(in, d);
  return Status::Ok();
}

}  // namespace

void MeasureInView(const TrialInputs& in, SceneDraw* d) {
  const TabletopParams& p = *in.params;
  const Scene& scene = d->scene;
  const Pose T_cam_world = scene.T_world_cams[0].inverse();
  for (const auto& o : scene.objects) {
    const PreparedModel& pm = FindModel(*in.models, o.model_id);
    d->in_frame.push_back(InFrameFraction(pm.points, T_cam_world * o.T_world_obj, d->view.intrinsics));
  }
  const int n_obj = static_cast<int>(scene.objects.size());
  std::vector<int> px(n_obj + 2, 0);
  for (const uint16_t id : d->view.mask.data) {
    if (id >= 1 && id <= n_obj) ++px[id];
  }
  d->num_in_view = 0;
  for (int k = 0; k < n_obj; ++k) {
    d->visible_px.push_back(px[scene.objects[k].instance_id]);
    const bool in_view = d->in_frame[k] >= p.min_in_frame_fraction && d->visible_px[k] >= p.min_visible_px &&
                         d->visible_px[k] > 0;
    d->in_view.push_back(in_view);
    d->num_in_view += in_view;
  }
}

namespace {

/// The draws of one object count (DrawObjects): the kept one, the last composition error, totals.
struct DrawRound {
  std::optional<SceneDraw> kept;
  Status last_error = Status::Ok();
  int draws = 0;
  double scene_ms = 0.0, render_ms = 0.0;
};
/// Up to max_view_redraws draws of `count` objects into `round` (DrawScene); round->kept stays empty
/// when none could be arranged. `prefix` names the draws' random streams.
Status DrawObjects(const TrialPlan& trial, const TrialInputs& in, WorkerContext& context, int count,
                   const std::string& prefix, DrawRound* round) {
  const TabletopParams& p = *in.params;
  ModelDraw models(trial, in, count, prefix == "scene" ? "models" : prefix + "/models");
  const TabletopSceneParams sp = SceneParamsFor(trial, p, count);
  PB_ASSIGN_OR_RETURN(Renderer * renderer, context.GetRenderer());
  RenderOptions options;
  options.normals = p.noise == "kinect";
  options.mask = true;
  const DrawSetup setup{renderer, MakeTableModel(sp), CameraIntrinsics::KinectV1(p.width, p.height), options};
  for (int attempt = 0; attempt < p.max_view_redraws; ++attempt) {
    ++round->draws;
    // The first draw uses the "<prefix>" stream, redraw k the "<prefix>#k" stream: a scene accepted at
    // its first draw does not depend on max_view_redraws.
    const std::string stream = attempt == 0 ? prefix : prefix + "#" + std::to_string(attempt);
    const auto t_scene = Clock::now();
    auto scene = MakeTabletopScene(models.models(), sp, StreamSeed(in.seed, trial.id, stream));
    round->scene_ms += MsSince(t_scene);
    if (!scene.ok()) {
      // A draw of models that cannot be arranged (e.g. a large open box as the occluder of a
      // visibility bin): the next draw also reshuffles the models.
      round->last_error = scene.status();
      models.Reshuffle();
      continue;
    }
    SceneDraw d;
    PB_RETURN_IF_ERROR(RenderDraw(trial, in, setup, context, std::move(scene).value(), &d));
    d.params = sp;
    round->render_ms += d.render_ms;
    const bool all_in_view = d.num_in_view == static_cast<int>(d.scene.objects.size());
    if (!round->kept || d.num_in_view > round->kept->num_in_view) round->kept = std::move(d);
    if (all_in_view) break;
    // Some model draws cannot be arranged with all in view (e.g. a large open box as the occluder
    // hides a mug behind it): after every kReshuffleEvery rejected draws the models are reshuffled.
    constexpr int kReshuffleEvery = 8;
    if ((attempt + 1) % kReshuffleEvery == 0) models.Reshuffle();
  }
  return Status::Ok();
}

}  // namespace

Status DrawScene(const TrialPlan& trial, const TrialInputs& in, WorkerContext& context, SceneDraw* out) {
  DrawRound round;
  PB_RETURN_IF_ERROR(DrawObjects(trial, in, context, trial.num_objects, "scene", &round));
  // No draw of the planned objects could be arranged on the table (e.g. six objects on faces with
  // large footprints): one object fewer, on streams of its own, down to the fewest a scene needs (two
  // with an occluder or a visibility bin, else one). The rows say so in their message.
  const int fewest = trial.bin >= 0 || in.params->scene.num_occluders > 0 ? 2 : 1;
  std::string dropped;
  for (int count = trial.num_objects - 1; !round.kept && count >= fewest; --count) {
    dropped = "composed with " + std::to_string(count) + " of the " + std::to_string(trial.num_objects) +
              " drawn objects: no arrangement of all of them in " + std::to_string(in.params->max_view_redraws) +
              " draws (" + round.last_error.message() + ")";
    PB_RETURN_IF_ERROR(DrawObjects(trial, in, context, count, "scene/objects=" + std::to_string(count), &round));
  }
  if (!round.kept) return round.last_error;
  *out = std::move(*round.kept);
  out->draws = round.draws;
  out->scene_ms = round.scene_ms;
  out->render_ms = round.render_ms;
  out->composition_note = dropped;
  return Status::Ok();
}

}  // namespace perceptbench::experiments::p01
