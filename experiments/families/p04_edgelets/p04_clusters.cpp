// The "p04_clusters" family (p04_clusters.h): params, trials and report of Fig. 14.
#include "experiments/families/p04_edgelets/p04_clusters.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>

#include "datasets/core/rng.h"
#include "datasets/procedural/cad_library.h"
#include "experiments/evaluators/detection_metrics.h"
#include "experiments/evaluators/pose_metrics.h"
#include "experiments/families/kit/claims.h"
#include "experiments/families/kit/metric_sink.h"
#include "experiments/families/kit/row_index.h"
#include "experiments/families/kit/trial_rows.h"
#include "experiments/families/params_block.h"
#include "experiments/families/p04_edgelets/p04_clusters_params.h"
#include "experiments/families/p04_edgelets/p04_family.h"
#include "experiments/families/p04_edgelets/p04_scenes.h"
#include "experiments/families/p04_edgelets/p04_timing.h"
#include "experiments/runner/worker_context.h"
#include "methods/p04_edgelets/depth_regions.h"
#include "methods/p04_edgelets/p04_edgelets.h"
#include "methods/api/object_classifier.h"
#include "methods/register_builtin.h"
#include "renderers/views/organized_cloud.h"

namespace perceptbench::experiments {
namespace {

namespace edgelets = ::perceptbench::p04;
using reports::ResultRow;
using Clock = std::chrono::steady_clock;

using p04::ClusterParams;
using p04::Condition;
using p04::ConditionName;

struct ClusterRows {
  ClusterRows()
      : method_name(schema.Label("method_name", "registered method")),
        condition(schema.Label("condition", "isolated, occluded or touching")),
        target(schema.Label("target", "the target's category")),
        predicted(schema.Label("predicted", "VFH: top-1 label; edgelets: the best detection's label in the cluster")),
        correct(schema.Value("correct", "0/1", "VFH: top-1 is the target; edgelets: the target detected (IoU)")),
        mismatch(schema.Value("mismatch", "distance", "VFH: the nearest training view's histogram distance")),
        cluster_objects(schema.Value("cluster_objects", "objects", "objects with >= half their pixels in the cluster")),
        visible_fraction(schema.Value("visible_fraction", "fraction", "the target's visible fraction")),
        regions(schema.Value("regions", "boxes", "depth search regions of the frame")),
        cluster_points(schema.Value("cluster_points", "points", "points of the target's cluster")),
        pose_found(schema.Value("pose_found", "0/1", "the method gave the target a pose")),
        translation_error_m(schema.Value("translation_error_m", "m", "|t_est - t_true| of the target's pose")),
        rotation_error_deg(schema.Value("rotation_error_deg", "deg", "angle of R_est^T R_true")),
        attempts(schema.Value("attempts", "scenes", "scenes drawn until the cluster condition held")),
        method_ms(schema.Timing("method_ms", "VFH: Classify; edgelets: DetectInRegions")) {}
  kit::RowSchema schema;
  kit::LabelField method_name, condition, target, predicted;
  kit::ValueField correct, mismatch, cluster_objects, visible_fraction, regions, cluster_points, pose_found,
      translation_error_m, rotation_error_deg, attempts;
  kit::TimingField method_ms;
};
const ClusterRows& Rows() {
  static const ClusterRows kRows;
  return kRows;
}

/// One frame with its target's cluster.
struct ClusterFrame {
  Sample image;  // rgb (camera effects), clean depth, intrinsics, seed
  std::string target;
  Pose T_cam_obj;
  PixelBox visible_box;
  double visible_fraction = 0;
  edgelets::DepthRegions regions;
  int cluster = -1;  // index in regions.boxes of the target's cluster
  int cluster_objects = 0;
  int attempts = 0;
  std::vector<Eigen::Vector3f> points;  // the cluster's points, camera frame
};

// Pixels of instance `mask` whose component is `k`.
int PixelsIn(const BinaryMask& mask, const Image<int>& component, int k) {
  int n = 0;
  for (size_t i = 0; i < mask.data.size(); ++i) n += mask.data[i] && component.data[i] == k;
  return n;
}

class P04Clusters final : public PlannedExperiment {
 public:
  P04Clusters(std::shared_ptr<const Registries> methods, const ExperimentSpec& spec, ClusterParams params)
      : spec_(spec), p_(std::move(params)), methods_(std::move(methods)) {
    auto made = methods_->detectors_2d.Create(p_.detector.name, p_.detector.params).value();
    detector_.reset(static_cast<edgelets::EdgeletDetector*>(made.release()));
    vfh_ = methods_->classifiers.Create(p_.vfh.name, p_.vfh.params).value();
    for (Condition c : p_.conditions) {
      for (int i = 0; i < p_.per_condition; ++i) {
        char id[64];
        std::snprintf(id, sizeof(id), "condition=%s/frame=%03d", ConditionName(c), i);
        ids_.push_back(id);
        trial_conditions_.push_back(c);
      }
    }
  }

  const std::vector<std::string>& TrialIds() const override { return ids_; }
  const kit::RowSchema* RowFields() const override { return &Rows().schema; }

  std::vector<ResultRow> RunTrial(size_t index, WorkerContext& context) const override {
    kit::TrialRows rows(ids_[index], {});
    const std::vector<std::string> labels = {p_.detector.label, p_.vfh.label};
    const Status trained = training_.Run([&] { return Train(context); }, context.stop());
    if (!trained.ok()) return rows.FailAll(labels, trained);
    ClusterFrame frame;
    const Status made = MakeFrame(index, context, &frame);
    if (!made.ok()) return rows.FailAll(labels, made);
    rows.Add(RunEdgelets(frame, rows));
    rows.Add(RunVfh(frame, rows));
    return rows.Take();
  }

  Status Aggregate(const std::vector<ResultRow>& rows, reports::ExperimentReport* report) const override;

 private:
  CameraIntrinsics Intrinsics() const { return CameraIntrinsics::KinectV1(p_.scene.width, p_.scene.height); }

  Status Train(WorkerContext& context) const {
    const p04::TrainingViewSettings settings{p_.scene.views, p_.scene.paper_view_counts, p_.scene.crop_margin_px,
                                             std::nullopt};
    PB_ASSIGN_OR_RETURN(std::vector<LabeledSample> views,
                        p04::RenderTrainingViews(p_.scene.objects, settings, Intrinsics(), spec_.seed, context,
                                                 &placements_));
    PB_RETURN_IF_ERROR(detector_->Train(views).WithContext("training " + p_.detector.label));
    // VFH learns each view's segmented cloud (its depth on the object).
    for (LabeledSample& v : views) {
      std::vector<Eigen::Vector3f> points;
      const CameraIntrinsics& k = *v.sample.intrinsics;
      for (int y = 0; y < v.sample.depth.height; ++y) {
        for (int x = 0; x < v.sample.depth.width; ++x) {
          const float z = v.sample.depth.at(x, y);
          if (z > 0) points.emplace_back(float((x - k.cx) * z / k.fx), float((y - k.cy) * z / k.fy), z);
        }
      }
      if (auto d = edgelets::MakeViewDepth(v.sample.depth, v.sample.intrinsics, {}, 0)) view_centroids_[v.sample.id] = d->centroid;
      v.sample.cloud = PointsToCloud(points);
    }
    return vfh_->Train(views).WithContext("training " + p_.vfh.label);
  }

  // The scene of one frame: the target alone, or with a distractor neighbour as MakeTabletopScene's occluder.
  Result<Scene> DrawScene(Condition c, const std::vector<CadModel>& models, uint64_t seed) const {
    TabletopSceneParams sp = p_.scene.scene;
    sp.num_objects = -1, sp.num_cameras = 1;
    sp.num_occluders = c == Condition::kIsolated ? 0 : 1;
    if (c == Condition::kOccluded) {
      sp.target_visib_fract_min = p_.occluded_visible_min, sp.target_visib_fract_max = p_.occluded_visible_max;
    }
    if (c == Condition::kTouching) {
      sp.occluder_max_gap_m = p_.touching_gap_m;
      sp.target_visib_fract_min = p_.touching_visible_min, sp.target_visib_fract_max = 1.0;
    }
    return MakeTabletopScene(models, sp, seed);
  }

  Status MakeFrame(size_t index, WorkerContext& context, ClusterFrame* out) const {
    const std::string& id = ids_[index];
    const Condition c = trial_conditions_[index];
    Rng rng(StreamSeed(spec_.seed, id, "p04_cluster"));
    out->target = p_.scene.objects[index % p_.scene.objects.size()];
    std::vector<CadModel> models;
    PB_ASSIGN_OR_RETURN(CadModel target, procedural::MakeCadModel(out->target, 0, spec_.seed));
    models.push_back(std::move(target));
    std::string last;
    for (int a = 0; a < p_.attempts; ++a) {
      out->attempts = a + 1;
      models.resize(1);
      if (c != Condition::kIsolated) {
        const std::string& d = p_.scene.distractors[size_t(rng() % p_.scene.distractors.size())];
        PB_ASSIGN_OR_RETURN(CadModel n, procedural::MakeCadModel(d, int(rng() % p04::kDistractorVariants), spec_.seed));
        models.push_back(std::move(n));
      }
      // A neighbour that MakeTabletopScene cannot place as asked (too small to hide the target, no room) is redrawn.
      Result<Scene> scene = DrawScene(c, models, StreamSeed(spec_.seed, id, "scene_" + std::to_string(a)));
      if (!scene.ok()) {
        last = scene.status().message();
        continue;
      }
      PB_RETURN_IF_ERROR(RenderFrame(models, *scene, id, context, out));
      last = "the target's cluster does not hold it and its neighbour";
      if (c == Condition::kIsolated ? out->cluster_objects >= 1 : out->cluster_objects >= 2) return Status::Ok();
    }
    return InvalidInput("no scene of the condition in " + std::to_string(p_.attempts) + " attempts (last: " + last + ")");
  }

  Status RenderFrame(const std::vector<CadModel>& models, const Scene& scene, const std::string& id,
                     WorkerContext& context, ClusterFrame* out) const {
    const TabletopSceneParams& sp = p_.scene.scene;
    const Pose& T_world_cam = scene.T_world_cams[0];
    PB_ASSIGN_OR_RETURN(p04::SceneImage rendered,
                        p04::RenderSceneImage(models, scene, sp, T_world_cam, Intrinsics(), spec_.seed, context));
    // The empty scene: the table alone from the same camera (the paper saves it "prior to the introduction of objects").
    PB_ASSIGN_OR_RETURN(Renderer * renderer, context.GetRenderer());
    const CadModel table = MakeTableModel(sp);
    PB_ASSIGN_OR_RETURN(MeshHandle th, context.UploadOnce("p04_table/" + std::to_string(spec_.seed), *table.mesh));
    PB_ASSIGN_OR_RETURN(RenderedView empty, renderer->Render(Intrinsics(), T_world_cam,
                                                             {{th, scene.supports[0].T_world_obj, 1}}, p04::ViewOptions()));
    out->image.id = id;
    PB_ASSIGN_OR_RETURN(out->image.rgb, ApplyCameraEffects(rendered.view.rgb, p_.scene.effects,
                                                           StreamSeed(spec_.seed, id, "camera_effects")));
    out->image.depth = rendered.view.depth;
    out->image.intrinsics = Intrinsics();
    out->image.seed = StreamSeed(spec_.seed, id, "method");
    out->T_cam_obj = T_world_cam.inverse() * scene.objects[0].T_world_obj;
    const ObjectImageTruth& gt = rendered.truth[0];
    out->visible_box = gt.box_visible;
    out->visible_fraction = gt.visible_fraction;
    PB_ASSIGN_OR_RETURN(out->regions, edgelets::DepthSearchRegions(rendered.view.depth, empty.depth, p_.regions));
    // The target's cluster: the region holding most of its visible pixels.
    out->cluster = -1, out->cluster_objects = 0;
    int best = 0;
    for (size_t k = 0; k < out->regions.boxes.size(); ++k) {
      const int n = PixelsIn(gt.mask_visible, out->regions.component, int(k));
      if (n > best) best = n, out->cluster = int(k);
    }
    if (out->cluster < 0) return Status::Ok();
    for (const ObjectImageTruth& t : rendered.truth) {
      out->cluster_objects += t.px_visible > 0 && 2 * PixelsIn(t.mask_visible, out->regions.component, out->cluster) >= t.px_visible;
    }
    const CameraIntrinsics k = Intrinsics();
    out->points.clear();
    for (int v = 0; v < k.height; ++v) {
      for (int u = 0; u < k.width; ++u) {
        if (out->regions.component.at(u, v) != out->cluster) continue;
        const float z = out->image.depth.at(u, v);
        out->points.emplace_back(float((u - k.cx) * z / k.fx), float((v - k.cy) * z / k.fy), z);
      }
    }
    return Status::Ok();
  }

  void Common(const ClusterFrame& frame, const MethodSpec& m, ResultRow* row) const {
    const ClusterRows& f = Rows();
    f.method_name.Set(row, m.name);
    f.condition.Set(row, ConditionName(Condition(trial_conditions_[RowIndexOf(row->trial_id)])));
    f.target.Set(row, frame.target);
    f.cluster_objects.Set(row, frame.cluster_objects);
    f.visible_fraction.Set(row, frame.visible_fraction);
    f.regions.Set(row, double(frame.regions.boxes.size()));
    f.cluster_points.Set(row, double(frame.points.size()));
    f.attempts.Set(row, frame.attempts);
  }

  size_t RowIndexOf(const std::string& trial_id) const {
    return size_t(std::find(ids_.begin(), ids_.end(), trial_id) - ids_.begin());
  }

  void RecordPose(const std::optional<Pose>& estimate, const ClusterFrame& frame, ResultRow* row) const {
    const ClusterRows& f = Rows();
    f.pose_found.Set(row, estimate ? 1.0 : 0.0);
    if (!estimate) return;
    f.translation_error_m.Set(row, evaluators::TranslationError(*estimate, frame.T_cam_obj));
    f.rotation_error_deg.Set(row, evaluators::RotationErrorDeg(*estimate, frame.T_cam_obj));
  }

  // The object pose of a detection or retrieval of view `view_id` whose view-camera frame maps by T_cam_view.
  std::optional<Pose> ObjectPose(const Pose& T_cam_view, const std::string& view_id) const {
    auto it = placements_.find(view_id);
    if (it == placements_.end()) return std::nullopt;
    return T_cam_view * it->second.T_obj_cam.inverse();
  }

  ResultRow RunEdgelets(const ClusterFrame& frame, const kit::TrialRows& rows) const {
    const ClusterRows& f = Rows();
    ResultRow row = rows.Start(p_.detector.label);
    Common(frame, p_.detector, &row);
    const auto t0 = Clock::now();
    const DetectionResult r = detector_->DetectInRegions(frame.image, frame.regions.boxes);
    f.method_ms.Set(&row, std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    if (!r.status.ok()) {
      kit::MarkFailed(&row, r.status);
      return row;
    }
    const PixelBox& t = frame.visible_box;
    const evaluators::Box2d truth{double(t.u_min), double(t.v_min), double(t.u_max + 1), double(t.v_max + 1)};
    const Detection2d* hit = nullptr;
    std::string predicted;
    for (const Detection2d& d : r.detections) {  // best first
      const evaluators::Box2d b{d.box.x_min, d.box.y_min, d.box.x_max, d.box.y_max};
      if (predicted.empty() && frame.cluster >= 0) {
        const ImageBox& c = frame.regions.boxes[size_t(frame.cluster)];
        const double cx = 0.5 * (d.box.x_min + d.box.x_max), cy = 0.5 * (d.box.y_min + d.box.y_max);
        if (cx >= c.x_min && cx < c.x_max && cy >= c.y_min && cy < c.y_max) predicted = d.label;
      }
      if (!hit && d.label == frame.target && evaluators::IntersectionOverUnion(truth, b) >= p_.iou_threshold) hit = &d;
    }
    f.predicted.Set(&row, predicted);
    f.correct.Set(&row, hit ? 1.0 : 0.0);
    std::optional<Pose> pose;
    if (hit && hit->T_cam_obj) pose = ObjectPose(*hit->T_cam_obj, hit->template_id);
    RecordPose(pose, frame, &row);
    return row;
  }

  ResultRow RunVfh(const ClusterFrame& frame, const kit::TrialRows& rows) const {
    const ClusterRows& f = Rows();
    ResultRow row = rows.Start(p_.vfh.label);
    Common(frame, p_.vfh, &row);
    Sample cluster;
    cluster.id = frame.image.id;
    cluster.seed = frame.image.seed;
    cluster.cloud = PointsToCloud(frame.points);
    const auto t0 = Clock::now();
    const ClassificationResult r = vfh_->Classify(cluster);
    f.method_ms.Set(&row, std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    if (!r.status.ok() || r.ranking.empty()) {
      kit::MarkFailed(&row, r.status.ok() ? InternalError("empty ranking") : r.status);
      return row;
    }
    const LabelScore& top = r.ranking.front();
    f.predicted.Set(&row, top.label);
    f.correct.Set(&row, top.label == frame.target ? 1.0 : 0.0);
    f.mismatch.Set(&row, top.distance);
    // pcl_vfh_nn_pose's estimate: the nearest view's pose, its cloud's centroid moved onto the cluster's.
    std::optional<Pose> pose;
    auto c = view_centroids_.find(top.nearest_id);
    if (c != view_centroids_.end() && !frame.points.empty()) {
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
      for (const Eigen::Vector3f& q : frame.points) centroid += q.cast<double>();
      centroid /= double(frame.points.size());
      pose = ObjectPose(Pose(Eigen::Translation3d(centroid - c->second)), top.nearest_id);
    }
    RecordPose(pose, frame, &row);
    return row;
  }

  ExperimentSpec spec_;
  ClusterParams p_;
  std::shared_ptr<const Registries> methods_;
  std::unique_ptr<edgelets::EdgeletDetector> detector_;
  std::unique_ptr<ObjectClassifier> vfh_;
  std::vector<std::string> ids_;
  std::vector<Condition> trial_conditions_;
  RunOnce training_;
  mutable std::map<std::string, p04::ViewPlacement> placements_;  // by view id; written once, by Train
  mutable std::map<std::string, Eigen::Vector3d> view_centroids_;  // by view id: its cloud's centroid
};

// The values of `field` over the rows that hold it, in row order.
std::vector<double> Values(const kit::RowRefs& rows, const kit::ValueField& field) {
  std::vector<double> out;
  for (const ResultRow* r : rows) {
    if (auto v = field.Get(*r)) out.push_back(*v);
  }
  return out;
}

std::string Fixed(double v, int digits) {
  char b[32];
  std::snprintf(b, sizeof(b), "%.*f", digits, v);
  return b;
}

Status P04Clusters::Aggregate(const std::vector<ResultRow>& rows, reports::ExperimentReport* report) const {
  const ClusterRows& f = Rows();
  const kit::RowIndex index(rows);
  kit::MetricSink sink(report);
  reports::Table table{"fig14",
                       "Fig. 14: VFH top-1 on the target's depth cluster vs the edgelet detector in the cluster boxes",
                       {"condition", "method", "frames", "correct", "rate", "mismatch_mean", "pose_found",
                        "translation_error_m_median", "rotation_error_deg_median"},
                       {}};
  std::map<std::string, kit::FieldSummary> mismatch;
  for (const std::string& method : {p_.detector.label, p_.vfh.label}) {
    const kit::RowRefs mine = index.AllOk(method);
    for (Condition c : p_.conditions) {
      const std::string cond = ConditionName(c);
      const kit::RowRefs in = kit::Where(mine, f.condition, cond);
      const double hits = kit::Sum(in, f.correct);
      sink.Add("correct/" + method + "/" + cond, hits, reports::Direction::kHigherIsBetter);
      sink.Add("frames/" + method + "/" + cond, double(in.size()), reports::Direction::kHigherIsBetter);
      if (!in.empty()) sink.Add("rate/" + method + "/" + cond, hits / double(in.size()), reports::Direction::kHigherIsBetter);
      std::vector<double> t = Values(in, f.translation_error_m), r = Values(in, f.rotation_error_deg);
      auto median = [](std::vector<double> v) -> double {
        if (v.empty()) return NAN;
        std::sort(v.begin(), v.end());
        return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
      };
      const double tm = median(t), rm = median(r);
      if (!t.empty()) sink.Add("translation_error_m_median/" + method + "/" + cond, tm, reports::Direction::kLowerIsBetter);
      if (!r.empty()) sink.Add("rotation_error_deg_median/" + method + "/" + cond, rm, reports::Direction::kLowerIsBetter);
      const std::optional<kit::FieldSummary> mm = kit::Summarize(in, f.mismatch);
      if (mm) {
        mismatch[cond] = *mm;
        sink.Add("mismatch_mean/" + cond, mm->mean, reports::Direction::kLowerIsBetter);
      }
      table.rows.push_back({cond, method, std::to_string(in.size()), Fixed(hits, 0),
                            in.empty() ? "" : Fixed(hits / double(in.size()), 3), mm ? Fixed(mm->mean, 4) : "",
                            std::to_string(t.size()), t.empty() ? "" : Fixed(tm, 4), r.empty() ? "" : Fixed(rm, 1)});
    }
  }
  report->tables.push_back(std::move(table));
  // Sec. IV-D: "the mismatch score doubles as the point cloud is occluded by another object".
  if (mismatch.count("isolated") && mismatch.count("occluded")) {
    const kit::FieldSummary& a = mismatch["isolated"];
    const kit::FieldSummary& b = mismatch["occluded"];
    reports::Claim claim;
    claim.id = "vfh_mismatch_doubles_under_occlusion";
    claim.statement =
        "Sec. IV-D: the VFH mismatch (histogram intersection distance of the best match) doubles when the cluster is "
        "occluded: the mean over occluded clusters is at least 2x the mean over isolated ones";
    claim.unit = "ratio";
    const std::optional<p04::RatioEstimate> ratio = p04::RatioOfMeans(b.mean, b.sd, b.n, a.mean, a.sd, a.n);
    if (ratio) {
      claim.verdict = kit::VerdictFromInterval(ratio->low - 2.0, ratio->high - 2.0, /*above=*/true);
      claim.deciding_value = ratio->ratio, claim.interval_low = ratio->low, claim.interval_high = ratio->high;
      sink.Add("mismatch_ratio_occluded_isolated", ratio->ratio, reports::Direction::kHigherIsBetter);
      claim.evidence = "mean mismatch occluded " + Fixed(b.mean, 4) + " (n = " + std::to_string(b.n) + ") / isolated " +
                       Fixed(a.mean, 4) + " (n = " + std::to_string(a.n) + ") = " + Fixed(ratio->ratio, 2) +
                       "x, 95 % [" + Fixed(ratio->low, 2) + ", " + Fixed(ratio->high, 2) + "] (delta method, log ratio)";
    } else {
      claim.verdict = reports::ClaimVerdict::kInconclusive;
      claim.evidence = "too few clusters for a ratio";
    }
    report->claims.push_back(std::move(claim));
  }
  return Status::Ok();
}

}  // namespace

Result<std::unique_ptr<PlannedExperiment>> PlanP04Clusters(const ExperimentSpec& spec, const FamilyContext& context) {
  ClusterParams params;
  PB_RETURN_IF_ERROR(p04::ReadClusterParams(spec, *context.methods, &params));
  return std::unique_ptr<PlannedExperiment>(new P04Clusters(context.methods, spec, std::move(params)));
}

}  // namespace perceptbench::experiments
