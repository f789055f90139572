#include "experiments/families/p04_edgelets/p04_detection.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <set>

#include "datasets/core/rng.h"
#include "datasets/procedural/cad_library.h"
#include "experiments/evaluators/detection_metrics.h"
#include "experiments/evaluators/fppi_metrics.h"
#include "experiments/families/kit/overlay_picture.h"
#include "experiments/families/kit/trial_rows.h"
#include "experiments/families/p04_edgelets/p04_family.h"
#include "experiments/families/p04_edgelets/p04_scenes.h"
#include "experiments/runner/worker_context.h"
#include "methods/register_builtin.h"
#include "renderers/views/image_truth.h"

namespace perceptbench::experiments {
namespace {

using p04::BoxRecord;
using p04::P04Params;
using p04::Rows;
using reports::ResultRow;
using Clock = std::chrono::steady_clock;

using p04::kDistractorVariants;

int UniformInt(Rng& rng, int lo, int hi) { return lo + int(rng() % uint64_t(hi - lo + 1)); }

/// One test image with its truth.
struct TestImage {
  Sample sample;
  std::vector<BoxRecord> truth;  // score = the target's visible fraction; flag = ignored
  int targets = 0, ignored = 0, distractors = 0;
  double clutter_share = 0, distance_m = 0, min_visible = 1;
  std::vector<p04::TargetPlacement> placements;  // the scored targets (recall diagnostics)
};

class P04Detection final : public PlannedExperiment {
 public:
  P04Detection(std::shared_ptr<const Registries> methods, const ExperimentSpec& spec, P04Params params)
      : spec_(spec), p_(std::move(params)), methods_(std::move(methods)) {
    for (const auto& m : p_.methods) detectors_.push_back(methods_->detectors_2d.Create(m.name, m.params).value());
    labels_ = MethodLabels(p_.methods);
    if (p_.osd) {
      for (const OsdSceneInfo& scene : p_.osd->test) ids_.push_back("scene=" + scene.Name());
    }
    for (int i = 0; i < p_.images && !p_.osd; ++i) {
      char id[32];
      std::snprintf(id, sizeof(id), "image=%03d", i);
      ids_.push_back(id);
    }
  }

  const std::vector<std::string>& TrialIds() const override { return ids_; }

  std::vector<ResultRow> RunTrial(size_t index, WorkerContext& context) const override {
    kit::TrialRows rows(ids_[index], {});
    const Status trained = training_.Run([&] { return Train(context); }, context.stop());
    if (!trained.ok()) return rows.FailAll(labels_, trained);
    TestImage image;
    // Seeded by the family's own id, without a protocol prefix: every variant of a sweep sees the same images
    // (p04_validation compares its settings on common images).
    const Status made = p_.osd ? OsdImage(index, &image) : MakeImage(ids_[index], context, &image);
    if (!made.ok()) return rows.FailAll(labels_, made);
    for (size_t m = 0; m < detectors_.size(); ++m) {
      ResultRow row = RunMethod(m, image, rows);
      if (int(index) < p_.picture_images && row.status == reports::RowStatus::kOk) {
        auto path = Picture(context, image, p04::DecodeBoxes(Rows().detections.Get(row)).value(), labels_[m]);
        Rows().picture.Set(&row, path.ok() ? *path : "");
        if (!path.ok()) row.message = "picture: " + path.status().message();
      }
      rows.Add(std::move(row));
    }
    return rows.Take();
  }

  Status Aggregate(const std::vector<ResultRow>& rows, reports::ExperimentReport* report) const override {
    return p04::AggregateP04Rows(rows, p_, report);
  }
  const kit::RowSchema* RowFields() const override { return &Rows().schema; }
  std::optional<std::vector<std::string>> MetricNames() const override { return p04::P04MetricNames(p_); }

 private:
  CameraIntrinsics Intrinsics() const { return CameraIntrinsics::KinectV1(p_.width, p_.height); }

  /// Every detector learns the hemisphere views of every object (p04_scenes.h, RenderTrainingViews).
  /// With `osd:`, the objects of the training scenes (p04_osd.h).
  Status Train(WorkerContext& context) const {
    p04::TrainingViewSettings settings{p_.views, p_.paper_view_counts, p_.crop_margin_px, std::nullopt};
    if (p_.view_camera_effects) settings.camera_effects = p_.effects;
    PB_ASSIGN_OR_RETURN(std::vector<LabeledSample> views,
                        p_.osd ? p04::OsdTrainingViews(*p_.osd, p_.crop_margin_px)
                               : p04::RenderTrainingViews(p_.objects, settings, Intrinsics(), spec_.seed, context,
                                                          &placements_));
    for (size_t m = 0; m < detectors_.size(); ++m) {
      PB_RETURN_IF_ERROR(context.stop().Check("training"));
      if (Status s = detectors_[m]->Train(views); !s.ok()) return s.WithContext("training " + labels_[m]);
    }
    return Status::Ok();
  }

  /// The image's objects: target 0, the distractors (so the scene's occluders, objects 1..n, are clutter), the
  /// other targets. Drawn from the image's own stream.
  Result<std::vector<CadModel>> DrawModels(const std::string& trial_id, std::vector<size_t>* targets) const {
    Rng rng(StreamSeed(spec_.seed, trial_id, "p04_objects"));
    const int k = UniformInt(rng, p_.targets_min, p_.targets_max);
    std::vector<std::string> chosen = p_.objects;
    for (int i = 0; i < k; ++i) std::swap(chosen[i], chosen[UniformInt(rng, i, int(chosen.size()) - 1)]);
    const int d = p_.distractors.empty() ? 0 : UniformInt(rng, p_.distractors_min, p_.distractors_max);
    std::vector<CadModel> models;
    PB_ASSIGN_OR_RETURN(CadModel first, procedural::MakeCadModel(chosen[0], 0, spec_.seed));
    models.push_back(std::move(first));
    targets->push_back(0);
    // Distinct distractors (a scene holds each model once): a pick already in the scene is redrawn (ReadImages
    // keeps the count within the distinct models).
    std::set<std::pair<std::string, int>> drawn;
    for (int i = 0; i < d; ++i) {
      std::pair<std::string, int> pick;
      do {
        pick.first = p_.distractors[UniformInt(rng, 0, int(p_.distractors.size()) - 1)];
        pick.second = UniformInt(rng, 0, kDistractorVariants - 1);
      } while (!drawn.insert(pick).second);
      PB_ASSIGN_OR_RETURN(CadModel m, procedural::MakeCadModel(pick.first, pick.second, spec_.seed));
      models.push_back(std::move(m));
    }
    for (int i = 1; i < k; ++i) {
      targets->push_back(models.size());
      PB_ASSIGN_OR_RETURN(CadModel m, procedural::MakeCadModel(chosen[i], 0, spec_.seed));
      models.push_back(std::move(m));
    }
    return models;
  }

  Status MakeImage(const std::string& trial_id, WorkerContext& context, TestImage* out) const {
    std::vector<size_t> targets;
    PB_ASSIGN_OR_RETURN(std::vector<CadModel> models, DrawModels(trial_id, &targets));
    TabletopSceneParams sp = p_.scene;
    sp.num_objects = -1;
    sp.num_cameras = 1;
    sp.num_occluders = std::min<int>(sp.num_occluders, int(models.size() - targets.size()));
    PB_ASSIGN_OR_RETURN(Scene scene, MakeTabletopScene(models, sp, StreamSeed(spec_.seed, trial_id, "p04_scene")));
    const Pose& T_world_cam = scene.T_world_cams[0];
    PB_ASSIGN_OR_RETURN(p04::SceneImage rendered,
                        p04::RenderSceneImage(models, scene, sp, T_world_cam, Intrinsics(), spec_.seed, context));
    const RenderedView& view = rendered.view;
    const std::vector<ObjectImageTruth>& truth = rendered.truth;
    PB_ASSIGN_OR_RETURN(out->sample.rgb,
                        ApplyCameraEffects(view.rgb, p_.effects, StreamSeed(spec_.seed, trial_id, "camera_effects")));
    out->sample.id = trial_id;
    out->sample.depth = view.depth;
    out->sample.intrinsics = Intrinsics();
    out->sample.seed = StreamSeed(spec_.seed, trial_id, "method");
    out->distractors = int(models.size() - targets.size());
    BinaryMask target_mask(p_.width, p_.height, 1, 0);
    double distance = 0;
    for (size_t t : targets) {
      const ObjectImageTruth& gt = truth[t];
      distance += (T_world_cam.inverse() * scene.objects[t].T_world_obj).translation().norm() / targets.size();
      for (size_t i = 0; i < gt.mask_visible.data.size(); ++i) target_mask.data[i] |= gt.mask_visible.data[i];
      if (gt.box_visible.empty()) continue;
      const bool ignore = gt.visible_fraction < p_.ignore_visible_below;
      out->truth.push_back({models[t].category, gt.visible_fraction, double(gt.box_visible.u_min),
                            double(gt.box_visible.v_min), double(gt.box_visible.u_max + 1),
                            double(gt.box_visible.v_max + 1), ignore});
      out->targets += ignore ? 0 : 1;
      out->ignored += ignore ? 1 : 0;
      out->min_visible = std::min(out->min_visible, gt.visible_fraction);
      if (!ignore) {
        out->placements.push_back({models[t].category, models[t].mesh, T_world_cam.inverse() * scene.objects[t].T_world_obj});
      }
    }
    out->distance_m = distance;
    PB_ASSIGN_OR_RETURN(out->clutter_share, p04::EdgeClutterShare(out->sample.rgb, target_mask, p_.canny_low, p_.canny_high));
    return Status::Ok();
  }

  /// A test scene of `osd:` (p04_osd.h): its image, every object's box as a target, no distractor count.
  Status OsdImage(size_t index, TestImage* out) const {
    PB_ASSIGN_OR_RETURN(p04::OsdTestImage scene, p04::LoadOsdTestImage(*p_.osd, p_.osd->test[index]));
    out->sample = std::move(scene.sample);
    out->sample.id = ids_[index];
    out->sample.seed = StreamSeed(spec_.seed, ids_[index], "method");
    out->truth = std::move(scene.truth);
    out->targets = int(out->truth.size());
    out->distance_m = scene.distance_m;
    PB_ASSIGN_OR_RETURN(out->clutter_share,
                        p04::EdgeClutterShare(out->sample.rgb, scene.objects, p_.canny_low, p_.canny_high));
    return Status::Ok();
  }

  ResultRow RunMethod(size_t m, const TestImage& image, const kit::TrialRows& rows) const {
    const p04::P04Rows& f = Rows();
    ResultRow row = rows.Start(labels_[m]);
    f.method_name.Set(&row, p_.methods[m].name);
    f.truth.Set(&row, p04::EncodeBoxes(image.truth));
    f.targets.Set(&row, image.targets);
    f.ignored.Set(&row, image.ignored);
    f.distractors.Set(&row, image.distractors);
    f.clutter_share.Set(&row, image.clutter_share);
    f.distance_m.Set(&row, image.distance_m);
    f.min_visible_fraction.Set(&row, image.min_visible);
    const auto t0 = Clock::now();
    const DetectionResult r = detectors_[m]->Detect(image.sample);
    f.detect.Set(&row, std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    for (const auto& stage : r.times.stages) f.stage.At("stage." + stage.stage).Set(&row, stage.ms);
    if (!r.status.ok()) {
      kit::MarkFailed(&row, r.status);
      return row;
    }
    std::vector<BoxRecord> found;
    std::vector<evaluators::DetectionBox> boxes;
    for (const Detection2d& d : r.detections) {
      found.push_back({d.label, d.score, d.box.x_min, d.box.y_min, d.box.x_max, d.box.y_max, false});
      boxes.push_back({0, d.label, {d.box.x_min, d.box.y_min, d.box.x_max, d.box.y_max}, d.score});
    }
    std::vector<evaluators::GroundTruthBox> truth;
    for (const BoxRecord& t : image.truth) truth.push_back({0, t.label, {t.x0, t.y0, t.x1, t.y1}, t.flag});
    f.detections.Set(&row, p04::EncodeBoxes(found));
    f.num_detections.Set(&row, double(found.size()));
    auto matches = evaluators::VocMatches(truth, boxes, p_.iou_threshold);
    if (!matches.ok()) {
      kit::MarkFailed(&row, matches.status(), "scoring");
      return row;
    }
    double tp = 0, fp = 0;
    for (const auto& c : *matches) {
      for (const auto& mt : c.matches) {
        tp += mt.outcome == evaluators::MatchOutcome::kTruePositive;
        fp += mt.outcome == evaluators::MatchOutcome::kFalsePositive;
      }
    }
    f.true_positives.Set(&row, tp);
    f.false_positives.Set(&row, fp);
    if (p_.recall_stages) {
      const Status s = p04::RecordRecallStages(*detectors_[m], image.sample, image.placements, placements_,
                                               Intrinsics(), &row);
      if (!s.ok()) row.message = "recall_stages: " + s.message();
    }
    return row;
  }

  /// The image with its truth boxes (yellow; thin when ignored) and the method's best `picture_detections` boxes
  /// (green: on a truth box of its label at the IoU threshold, red: not), as the trial's artifact "<label>.png".
  Result<std::string> Picture(WorkerContext& context, const TestImage& image, const std::vector<BoxRecord>& found,
                              const std::string& label) const {
    RgbImage picture = image.sample.rgb;
    cv::Mat m(picture.height, picture.width, CV_8UC3, picture.data.data());  // our RGB order: Scalar(r, g, b)
    auto draw = [&](const BoxRecord& b, const kit::Rgb& c, int thickness) {
      cv::rectangle(m, cv::Point(int(b.x0), int(b.y0)), cv::Point(int(b.x1) - 1, int(b.y1) - 1),
                    cv::Scalar(c.r, c.g, c.b), thickness);
    };
    for (const BoxRecord& t : image.truth) draw(t, kit::kMissedColour, t.flag ? 1 : 2);
    for (size_t i = 0; i < found.size() && int(i) < p_.picture_detections; ++i) {
      bool hit = false;
      for (const BoxRecord& t : image.truth) {
        hit = hit || (!t.flag && t.label == found[i].label &&
                      evaluators::IntersectionOverUnion({t.x0, t.y0, t.x1, t.y1},
                                                        {found[i].x0, found[i].y0, found[i].x1, found[i].y1}) >=
                          p_.iou_threshold);
      }
      draw(found[i], hit ? kit::kCorrectColour : kit::kWrongColour, 1);
    }
    return kit::WritePicture(context, label, picture);
  }

  ExperimentSpec spec_;
  P04Params p_;
  std::shared_ptr<const Registries> methods_;
  std::vector<std::unique_ptr<ObjectDetector2d>> detectors_;  // one per p_.methods entry, trained once
  std::vector<std::string> labels_;
  std::vector<std::string> ids_;
  RunOnce training_;
  mutable std::map<std::string, p04::ViewPlacement> placements_;  // by view id; written once, by Train
};

}  // namespace

Result<std::unique_ptr<PlannedExperiment>> PlanP04EdgeletDetection(const ExperimentSpec& spec,
                                                                   const FamilyContext& context) {
  P04Params params;
  PB_RETURN_IF_ERROR(p04::ReadP04Params(spec, *context.methods, &params));
  return std::unique_ptr<PlannedExperiment>(new P04Detection(context.methods, spec, std::move(params)));
}

}  // namespace perceptbench::experiments
