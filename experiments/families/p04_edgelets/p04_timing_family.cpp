#include "experiments/families/p04_edgelets/p04_timing_family.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <mutex>
#include <set>

#include "datasets/core/rng.h"
#include "datasets/procedural/cad_library.h"
#include "experiments/families/kit/trial_rows.h"
#include "experiments/families/p04_edgelets/p04_family.h"  // kDistractorVariants
#include "experiments/families/p04_edgelets/p04_timing.h"
#include "experiments/families/p04_edgelets/p04_timing_rows.h"
#include "experiments/runner/worker_context.h"
#include "methods/register_builtin.h"

namespace perceptbench::experiments {
namespace {

using p04::P04TimingParams;
using p04::TimingMode;
using p04::TimingRows;
using ::perceptbench::p04::EdgeletDetector;
using reports::ResultRow;

using p04::kDistractorVariants;

int UniformInt(Rng& rng, int lo, int hi) { return lo + int(rng() % uint64_t(hi - lo + 1)); }

/// Values made once on first use and dropped after their planned number of uses (a frame after the last search of it, a
/// training view set after the last library that holds it): concurrent callers of one key wait for one maker. A use
/// that is never made (a resumed or sharded run) only keeps the value longer.
template <class T>
class CountedCache {
 public:
  void Plan(const std::string& key) { ++planned_[key]; }

  Result<std::shared_ptr<const T>> Get(const std::string& key, const std::function<Result<T>()>& make,
                                       const StopToken& stop) const {
    std::shared_ptr<Entry> entry;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      auto& slot = entries_[key];
      if (!slot) {
        slot = std::make_shared<Entry>();
        slot->remaining = planned_.count(key) ? planned_.at(key) : 1;
      }
      entry = slot;
    }
    const Status made = entry->once.Run(
        [&]() -> Status {
          Result<T> value = make();
          if (!value.ok()) return value.status();
          entry->value = std::make_shared<const T>(std::move(value).value());
          return Status::Ok();
        },
        stop);
    if (!made.ok()) return made;
    std::lock_guard<std::mutex> lock(mutex_);
    if (--entry->remaining <= 0) entries_.erase(key);
    return entry->value;
  }

 private:
  struct Entry {
    RunOnce once;
    std::shared_ptr<const T> value;
    int remaining = 1;
  };
  std::map<std::string, int> planned_;
  mutable std::mutex mutex_;
  mutable std::map<std::string, std::shared_ptr<Entry>> entries_;
};

/// One image to search, with its scored and ignored targets.
struct TimingImage {
  Sample sample;
  std::vector<p04::TruthBox> truth;
  std::vector<bool> ignored;  // per truth box: below ignore_visible_below (neither a hit nor a miss)
  double clutter_share = 0;   // Fig. 11: edge pixels off the targets / all (EdgeClutterShare)
  int shown_distractors = 0;
};

/// A trained library.
struct TrainedLibrary {
  std::shared_ptr<ObjectDetector2d> owner;
  const EdgeletDetector* detector = nullptr;
  int views = 0;
  p04::LibraryFootprint footprint;
};

/// One planned search.
struct TimingTrial {
  std::string id, focus, image_key;
  std::vector<std::string> library;  // objects, in the order they were added
  int frame = 0, seed = 0;
};

std::string LibraryKey(std::vector<std::string> objects) {
  std::sort(objects.begin(), objects.end());
  std::string key;
  for (const std::string& o : objects) key += (key.empty() ? "" : "+") + o;
  return key;
}

class P04Timing final : public PlannedExperiment {
 public:
  P04Timing(std::shared_ptr<const Registries> methods, const ExperimentSpec& spec, P04TimingParams params)
      : spec_(spec), p_(std::move(params)), methods_(std::move(methods)) {
    if (p_.mode == TimingMode::kFirstDetection) {
      for (const std::string& target : p_.targets) {
        for (int k : p_.library_sizes) {
          for (int s = 0; s < p_.seeds; ++s) {
            char id[96];
            std::snprintf(id, sizeof(id), "target=%s/objects=%02d/seed=%03d", target.c_str(), k, s);
            Add({id, target, "target=" + target, p04::LibraryObjects(p_.objects, target, k), 0, s});
          }
        }
      }
    } else if (p_.clip_targets.empty()) {
      for (int f = 0; f < p_.frames; ++f) AddFrame("", p_.objects[size_t(f % p_.clip_objects)], f);
    } else {
      for (const std::string& c : p_.clip_targets) {
        for (int f = 0; f < p_.frames; ++f) AddFrame("clip=" + c + "/", c, f);
      }
    }
  }

  const std::vector<std::string>& TrialIds() const override { return ids_; }

  std::vector<ResultRow> RunTrial(size_t index, WorkerContext& context) const override {
    const TimingTrial& trial = trials_[index];
    const std::string label = p_.method.label;
    kit::TrialRows rows(trial.id, {});
    auto library = libraries_.Get(
        LibraryKey(trial.library), [&] { return Train(trial.library, context); }, context.stop());
    if (!library.ok()) return rows.FailAll({label}, library.status());
    auto image = images_.Get(
        trial.image_key, [&] { return MakeImage(trial, context); }, context.stop());
    if (!image.ok()) return rows.FailAll({label}, image.status());
    rows.Add(Search(trial, **library, **image, rows));
    return rows.Take();
  }

  Status Aggregate(const std::vector<ResultRow>& rows, reports::ExperimentReport* report) const override {
    return p04::AggregateP04Timing(rows, p_, report);
  }
  const kit::RowSchema* RowFields() const override { return &TimingRows().schema; }

 private:
  // The searches of frame f of a clip (`clip`: "" for the one shared clip, else "clip=<object>/").
  void AddFrame(const std::string& clip, const std::string& focus, int f) {
    for (int k : p_.library_sizes) {
      for (int s = 0; s < p_.seeds; ++s) {
        char id[64];
        std::snprintf(id, sizeof(id), "frame=%03d/objects=%02d/seed=%03d", f, k, s);
        char image[32];
        std::snprintf(image, sizeof(image), "frame=%03d", f);
        Add({clip + id, focus, clip + image, p04::LibraryObjects(p_.objects, focus, k), f, s});
      }
    }
  }

  void Add(TimingTrial t) {
    images_.Plan(t.image_key);
    const std::string key = LibraryKey(t.library);
    if (!library_keys_.count(key)) {
      library_keys_.insert(key);
      for (const std::string& o : t.library) views_.Plan(o);
    }
    libraries_.Plan(key);
    ids_.push_back(t.id);
    trials_.push_back(std::move(t));
  }

  CameraIntrinsics Intrinsics() const { return CameraIntrinsics::KinectV1(p_.width, p_.height); }

  Result<TrainedLibrary> Train(const std::vector<std::string>& objects, WorkerContext& context) const {
    std::vector<LabeledSample> views;
    for (const std::string& o : objects) {
      PB_ASSIGN_OR_RETURN(
          auto own,
          views_.Get(
              o, [&] { return p04::RenderTrainingViews({o}, p_.training, Intrinsics(), spec_.seed, context); },
              context.stop()));
      views.insert(views.end(), own->begin(), own->end());
    }
    PB_RETURN_IF_ERROR(context.stop().Check("training"));
    PB_ASSIGN_OR_RETURN(std::unique_ptr<ObjectDetector2d> made,
                        methods_->detectors_2d.Create(p_.method.name, p_.method.params));
    // Libraries of one run share their views' rank counts (the same libraries, each view ranked once).
    if (auto* edgelets = dynamic_cast<EdgeletDetector*>(made.get())) edgelets->ShareRankCounts(rank_counts_);
    PB_RETURN_IF_ERROR(made->Train(views).WithContext("training the library " + LibraryKey(objects)));
    TrainedLibrary out;
    out.owner = std::move(made);
    out.detector = dynamic_cast<const EdgeletDetector*>(out.owner.get());
    if (out.detector == nullptr) return InternalError("p04_edgelet_timing: the method is not p04_edgelets");
    out.views = int(views.size());
    out.footprint = p04::Footprint(*out.detector);
    return out;
  }

  /// The models of the trial's image: the target alone (first_detection), or the clip's objects with target 0 first,
  /// then the distractors (so the scene's occluders are clutter), then the other clip objects (the one shared clip; a
  /// per-object clip has its object alone as target).
  Result<std::vector<CadModel>> Models(const TimingTrial& trial, std::vector<size_t>* targets) const {
    std::vector<CadModel> models;
    auto add = [&](const std::string& category, int variant, bool target) -> Status {
      PB_ASSIGN_OR_RETURN(CadModel m, procedural::MakeCadModel(category, variant, spec_.seed));
      if (target) targets->push_back(models.size());
      models.push_back(std::move(m));
      return Status::Ok();
    };
    if (p_.mode == TimingMode::kFirstDetection) {
      PB_RETURN_IF_ERROR(add(trial.focus, 0, true));
      return models;
    }
    const bool shared = p_.clip_targets.empty();
    Rng rng(StreamSeed(spec_.seed, shared ? "clip" : "clip=" + trial.focus, "p04_objects"));
    PB_RETURN_IF_ERROR(add(shared ? p_.objects[0] : trial.focus, 0, true));
    // Distractors drawn without repeating a (category, variant): a scene holds each model once.
    std::set<std::pair<size_t, int>> drawn;
    while (int(drawn.size()) < std::min<int>(p_.clip_distractors, int(p_.distractors.size()) * kDistractorVariants)) {
      const size_t category = size_t(UniformInt(rng, 0, int(p_.distractors.size()) - 1));
      const int variant = UniformInt(rng, 0, kDistractorVariants - 1);
      if (!drawn.insert({category, variant}).second) continue;
      PB_RETURN_IF_ERROR(add(p_.distractors[category], variant, false));
    }
    for (int i = 1; shared && i < p_.clip_objects; ++i) PB_RETURN_IF_ERROR(add(p_.objects[size_t(i)], 0, true));
    return models;
  }

  /// The trial's image: first_detection, the target alone on the table, one scene per target; budget, frame
  /// `trial.frame` of the one clip (ClipCameraPoses about target 0). Camera effects seeded per image.
  Result<TimingImage> MakeImage(const TimingTrial& trial, WorkerContext& context) const {
    std::vector<size_t> targets;
    PB_ASSIGN_OR_RETURN(std::vector<CadModel> models, Models(trial, &targets));
    TabletopSceneParams sp = p_.scene;
    sp.num_objects = -1;
    sp.num_cameras = 1;
    sp.num_occluders = std::min<int>(sp.num_occluders, int(models.size() - targets.size()));
    const std::string scene_key = p_.mode == TimingMode::kFirstDetection ? trial.image_key
                                  : p_.clip_targets.empty()              ? std::string("clip")
                                                                         : "clip=" + trial.focus;
    PB_ASSIGN_OR_RETURN(Scene scene, MakeTabletopScene(models, sp, StreamSeed(spec_.seed, scene_key, "p04_scene")));
    TimingImage out;
    out.shown_distractors = int(models.size() - targets.size());
    if (p_.add_distractors) {
      out.shown_distractors =
          p_.frames > 1 ? int(std::lround(double(trial.frame) * out.shown_distractors / (p_.frames - 1))) : 0;
      LeaveOutDistractors(out.shown_distractors, &models, &scene, &targets);
    }
    Pose T_world_cam = scene.T_world_cams[0];
    if (p_.mode == TimingMode::kBudget) {
      const Eigen::Vector3d pivot = scene.objects[0].T_world_obj.translation();
      T_world_cam = p04::ClipCameraPoses(T_world_cam, pivot, p_.frames, p_.sweep_deg)[size_t(trial.frame)];
    }
    PB_ASSIGN_OR_RETURN(p04::SceneImage rendered,
                        p04::RenderSceneImage(models, scene, sp, T_world_cam, Intrinsics(), spec_.seed, context));
    PB_ASSIGN_OR_RETURN(out.sample.rgb, ApplyCameraEffects(rendered.view.rgb, p_.effects,
                                                           StreamSeed(spec_.seed, trial.image_key, "camera_effects")));
    out.sample.id = trial.image_key;
    out.sample.intrinsics = Intrinsics();
    BinaryMask target_mask(p_.width, p_.height, 1, 0);
    for (size_t t : targets) {
      const ObjectImageTruth& gt = rendered.truth[t];
      for (size_t i = 0; i < gt.mask_visible.data.size(); ++i) target_mask.data[i] |= gt.mask_visible.data[i];
      if (gt.box_visible.empty()) continue;
      out.truth.push_back({models[t].category,
                           {double(gt.box_visible.u_min), double(gt.box_visible.v_min),
                            double(gt.box_visible.u_max + 1), double(gt.box_visible.v_max + 1)}});
      out.ignored.push_back(gt.visible_fraction < p_.ignore_visible_below);
    }
    PB_ASSIGN_OR_RETURN(out.clutter_share,
                        p04::EdgeClutterShare(out.sample.rgb, target_mask, p_.canny_low, p_.canny_high));
    return out;
  }

  /// Keeps the first `shown` distractors of models / scene (those after target 0, before the other targets) and
  /// drops the others; `targets` are re-indexed.
  static void LeaveOutDistractors(int shown, std::vector<CadModel>* models, Scene* scene, std::vector<size_t>* targets) {
    std::vector<CadModel> kept_models;
    std::vector<ObjectInstance> kept_objects;
    std::vector<size_t> kept_targets;
    int distractors = 0;
    for (size_t i = 0; i < models->size(); ++i) {
      const bool target = std::count(targets->begin(), targets->end(), i) > 0;
      if (!target && distractors++ >= shown) continue;
      if (target) kept_targets.push_back(kept_models.size());
      kept_models.push_back((*models)[i]);
      kept_objects.push_back(scene->objects[i]);
    }
    *models = std::move(kept_models);
    scene->objects = std::move(kept_objects);
    *targets = std::move(kept_targets);
  }

  ResultRow Search(const TimingTrial& trial, const TrainedLibrary& library, const TimingImage& image,
                   const kit::TrialRows& rows) const {
    const p04::P04TimingRows& f = TimingRows();
    ResultRow row = rows.Start(p_.method.label);
    f.focus.Set(&row, trial.focus);
    f.clutter_share.Set(&row, image.clutter_share);
    f.shown_distractors.Set(&row, image.shown_distractors);
    f.library_key.Set(&row, LibraryKey(trial.library));
    f.library_objects.Set(&row, double(trial.library.size()));
    f.library_views.Set(&row, library.views);
    f.library_entries.Set(&row, double(library.footprint.entries));
    f.library_mb.Set(&row, library.footprint.bytes / 1e6);
    f.frame.Set(&row, trial.frame);
    f.seed.Set(&row, trial.seed);
    // Only the library's objects are searched for: other targets of the image are neither hits nor misses.
    std::vector<p04::TruthBox> truth;
    std::vector<bool> ignored;
    for (size_t t = 0; t < image.truth.size(); ++t) {
      if (!std::count(trial.library.begin(), trial.library.end(), image.truth[t].label)) continue;
      truth.push_back(image.truth[t]);
      ignored.push_back(image.ignored[t]);
    }
    f.truth.Set(&row, p04::EncodeTruth(truth, ignored));
    f.targets.Set(&row, double(std::count(ignored.begin(), ignored.end(), false)));
    p04::TimedSearchSettings settings;
    settings.iou_threshold = p_.iou_threshold;
    if (p_.mode == TimingMode::kFirstDetection) {
      settings.stop_at_first_correct = true;
    } else {
      settings.budget_ms = 1000.0 / p_.frame_rates.front();
    }
    const uint64_t seed = StreamSeed(spec_.seed, trial.id, "search");
    auto searched = p04::RunTimedSearch(*library.detector, image.sample, truth, settings, seed);
    if (!searched.ok()) {
      kit::MarkFailed(&row, searched.status());
      return row;
    }
    const p04::TimedSearch& s = *searched;
    f.edgelets.Set(&row, s.edgelets);
    f.edgelets_ms.Set(&row, s.edgelets_ms);
    f.search_ms.Set(&row, s.search_ms);
    f.pairs_tried.Set(&row, double(s.stats.pairs_tried));
    f.budget_spent.Set(&row, s.stats.budget_spent ? 1 : 0);
    f.matches.Set(&row, p04::EncodeMatches(s.matches));
    for (size_t i = 0; i < s.matches.size(); ++i) f.match_ms.At(p04::MatchTimeKey(i)).Set(&row, s.matches[i].search_ms);
    f.found.Set(&row, s.first_correct >= 0 ? 1 : 0);
    if (s.first_correct >= 0) {
      const p04::ScoredMatch& first = s.matches[size_t(s.first_correct)];
      f.pairs_to_first.Set(&row, double(first.pairs_tried));
      f.search_to_first_ms.Set(&row, first.search_ms);
      f.wrong_before_first.Set(&row, s.first_correct);
    }
    return row;
  }

  ExperimentSpec spec_;
  P04TimingParams p_;
  std::shared_ptr<const Registries> methods_;
  std::vector<TimingTrial> trials_;
  std::vector<std::string> ids_;
  std::set<std::string> library_keys_;
  CountedCache<std::vector<LabeledSample>> views_;  // per object
  CountedCache<TrainedLibrary> libraries_;          // per library key
  CountedCache<TimingImage> images_;                // per image key
  std::shared_ptr<::perceptbench::p04::RankCountCache> rank_counts_ =
      std::make_shared<::perceptbench::p04::RankCountCache>();  // every library's training
};

}  // namespace

Result<std::unique_ptr<PlannedExperiment>> PlanP04EdgeletTiming(const ExperimentSpec& spec,
                                                                const FamilyContext& context) {
  p04::P04TimingParams params;
  PB_RETURN_IF_ERROR(p04::ReadP04TimingParams(spec, *context.methods, &params));
  return std::unique_ptr<PlannedExperiment>(new P04Timing(context.methods, spec, std::move(params)));
}

}  // namespace perceptbench::experiments
