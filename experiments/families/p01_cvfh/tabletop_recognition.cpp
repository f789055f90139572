#include "experiments/families/p01_cvfh/tabletop_recognition.h"

#include <algorithm>
#include <cstdio>
#include <random>

#include "datasets/core/rng.h"
#include "experiments/families/kit/mesh_folder_dataset.h"
#include "experiments/families/kit/trial_rows.h"
#include "experiments/families/p01_cvfh/tabletop_family.h"
#include "methods/register_builtin.h"

namespace perceptbench::experiments {
namespace p01 {

std::vector<TrialPlan> PlanTrials(const TabletopParams& p, uint64_t seed) {
  std::vector<TrialPlan> trials;
  char id[96];
  if (p.dataset_kind == "bop") {
    for (size_t f = 0; f < p.bop.frames.size(); ++f) {
      std::snprintf(id, sizeof(id), "scene=%06d/im=%06d", p.bop.frames[f].scene_id, p.bop.frames[f].im_id);
      trials.push_back({id, p.bop.frames[f].objects, -1, static_cast<int>(f)});
    }
  } else if (!p.objects_per_scene.empty()) {
    for (size_t s = 0; s < p.objects_per_scene.size(); ++s) {
      std::snprintf(id, sizeof(id), "scene=%02zu", s + 1);
      trials.push_back({id, p.objects_per_scene[s], -1, static_cast<int>(s)});
    }
  } else if (p.scene_count > 0) {
    for (int s = 0; s < p.scene_count; ++s) {
      std::snprintf(id, sizeof(id), "scene=%03d", s + 1);
      Rng rng(StreamSeed(seed, id, "object_count"));
      std::uniform_int_distribution<int> count(p.min_objects, p.max_objects);
      trials.push_back({id, count(rng), -1, s});
    }
  } else {
    for (size_t b = 0; b < p.visible_bins.size(); ++b) {
      for (int s = 0; s < p.scenes_per_bin; ++s) {
        std::snprintf(id, sizeof(id), "visib=%.2f-%.2f/scene=%03d", p.visible_bins[b].first, p.visible_bins[b].second,
                      s + 1);
        Rng rng(StreamSeed(seed, id, "object_count"));
        std::uniform_int_distribution<int> count(std::max(p.min_objects, p.scene.num_occluders + 1),
                                                 std::max(p.max_objects, p.scene.num_occluders + 1));
        trials.push_back({id, count(rng), static_cast<int>(b), s});
      }
    }
  }
  return trials;
}

}  // namespace p01

namespace {

using p01::TabletopParams;
using p01::TrialPlan;
using reports::ResultRow;

class TabletopRecognition final : public PlannedExperiment {
 public:
  TabletopRecognition(std::shared_ptr<const Registries> methods, const ExperimentSpec& spec, TabletopParams params)
      : spec_(spec), params_(std::move(params)), methods_(std::move(methods)) {
    trials_ = p01::PlanTrials(params_, spec_.seed);
    for (const auto& t : trials_) ids_.push_back(t.id);
  }

  const std::vector<std::string>& TrialIds() const override { return ids_; }

  std::vector<ResultRow> RunTrial(size_t index, WorkerContext& context) const override {
    const TrialPlan& trial = trials_[index];
    if (Status ready = EnsureTrained(context); !ready.ok()) return FailTrial(trial, ready);
    const p01::TrialInputs in{&params_, &prepared_, &trained_, spec_.seed};
    p01::SceneDraw draw;
    const bool bop = params_.dataset_kind == "bop";
    const Status drawn = bop ? p01::ReadBopFrame(trial, in, context, &draw) : p01::DrawScene(trial, in, context, &draw);
    if (!drawn.ok()) return FailTrial(trial, drawn);
    auto rows = p01::RecognizeScene(trial, in, draw, context);
    if (!rows.ok()) return FailTrial(trial, rows.status());
    return std::move(rows).value();
  }

  Status Aggregate(const std::vector<ResultRow>& rows, reports::ExperimentReport* report) const override {
    p01::TabletopReportInput in{&params_, &trials_, {}};
    for (const auto& pm : prepared_) in.categories.push_back(pm.model.category);
    PB_RETURN_IF_ERROR(p01::AggregateTabletopRows(rows, in, report));
    p01::AddRecognitionGallery(rows, report);
    if (params_.folder) kit::AddMeshFolderReport(*params_.folder, report);
    return Status::Ok();
  }

  const kit::RowSchema* RowFields() const override { return &p01::Rows().schema; }
  std::optional<std::vector<std::string>> MetricNames() const override { return p01::TabletopMetricNames(params_); }

 private:
  /// One row per method for a trial that could not run: skipped when the real data (YCB) is absent
  /// (NotFound; the message names the missing path), failed otherwise (e.g. a missing input file).
  std::vector<ResultRow> FailTrial(const TrialPlan& trial, const Status& s) const {
    kit::TrialRows rows(trial.id, {});
    for (const auto& m : params_.methods) {
      ResultRow row = rows.Start(m.label);
      if (s.code() == StatusCode::kNotFound) {
        kit::MarkSkipped(&row, "real data absent: " + s.message());
      } else {
        kit::MarkFailed(&row, s);
      }
      rows.Add(std::move(row));
    }
    return rows.Take();
  }

  // Prepares the models and trains every method once, on the first worker that needs it (it renders
  // the training views with that worker's context); the others wait, lending their threads to the
  // methods' training (one method a thread). Depends only on the spec.
  Status EnsureTrained(WorkerContext& context) const {
    return train_once_.Run([&]() -> Status {
      PB_ASSIGN_OR_RETURN(prepared_, p01::PrepareModels(params_, spec_.seed));
      PB_ASSIGN_OR_RETURN(PoseTrainingSet training, p01::RenderTrainingSet(prepared_, params_, spec_.seed, context));
      PB_ASSIGN_OR_RETURN(trained_, CreateAndTrain(methods_->pose_estimators, params_.methods, training, context.stop(),
                                                    static_cast<int>(params_.methods.size())));
      return Status::Ok();
    }, context.stop());
  }

  ExperimentSpec spec_;
  TabletopParams params_;
  std::shared_ptr<const Registries> methods_;  // the run's method registries
  std::vector<TrialPlan> trials_;
  std::vector<std::string> ids_;
  RunOnce train_once_;
  mutable std::vector<p01::PreparedModel> prepared_;
  mutable std::vector<std::unique_ptr<PoseEstimator>> trained_;
};

}  // namespace

Result<std::unique_ptr<PlannedExperiment>> PlanP01TabletopRecognition(const ExperimentSpec& spec,
                                                                      const FamilyContext& context) {
  TabletopParams params;
  PB_RETURN_IF_ERROR(p01::ReadTabletopParams(spec, *context.methods, &params));
  return std::unique_ptr<PlannedExperiment>(new TabletopRecognition(context.methods, spec, std::move(params)));
}

}  // namespace perceptbench::experiments
