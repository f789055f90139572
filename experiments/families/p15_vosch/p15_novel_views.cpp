// Family p15_novel_views (paper p15 Sec. VI-C3, Table III): table-top scenes of database objects seen
// from three substantially different viewpoints in five conditions ((a) textured, (b) textureless,
// (c) similar shapes, (d) altered lighting, (e) arbitrary rotations). Each view is segmented as the
// paper does (p15_novel_scene.cpp); every cluster is classified by models trained on the whole
// turntable database (as Table II's training accuracy). Ground truth of a cluster: the object whose
// rendered mask covers most of its points; an object with no cluster of its own is a failed row.
//
// LSM's c (paper: "tested all the choices ... 10, 20, ... and set the best one", i.e. chosen on the
// test data): list several LSM entries with the same descriptor and classifier; table3 reports the
// best of them per cell (as the paper), table3_fixed_c the entry named in fixed_entries (chosen in
// advance), table3_vs_paper both next to the paper's value; every entry also gets its own metrics
// (p15_novel_report.cpp).
#include <cmath>
#include <cstdio>
#include <mutex>

#include "datasets/core/rng.h"
#include "experiments/families/kit/mesh_folder_dataset.h"
#include "experiments/families/kit/trained_classifiers.h"
#include "experiments/families/kit/trial_rows.h"
#include "experiments/families/p15_vosch/p15_descriptor_cache.h"
#include "experiments/families/p15_vosch/p15_families.h"
#include "experiments/families/p15_vosch/p15_novel_views.h"

namespace perceptbench::experiments {
namespace {

using p15::Cloud;
using reports::ResultRow;

class NovelViews final : public PlannedExperiment {
 public:
  NovelViews(std::shared_ptr<const Registries> methods, const ExperimentSpec& spec, p15::NovelParams params,
             std::vector<p15::DatabaseObject> objects, std::vector<std::string> notes)
      : spec_(spec),
        params_(std::move(params)),
        objects_(std::move(objects)),
        notes_(std::move(notes)),
        methods_(std::move(methods)),
        cache_(params_.descriptor_cache ? std::make_shared<p15::DescriptorCache>() : nullptr),
        trained_(p15::Labels(params_.methods),
                 MethodsFromSpecs(methods_->classifiers, params_.methods, p15::HandCache(cache_))) {
    for (size_t c = 0; c < params_.conditions.size(); ++c) {
      for (size_t v = 0; v < params_.viewpoints.size(); ++v) {
        for (const auto& o : params_.conditions[c].objects) {
          tests_.push_back({c, v, o});
          ids_.push_back("condition=" + params_.conditions[c].name + "/viewpoint=" + std::to_string(v) + "/object=" + o);
        }
      }
    }
    views_.resize(params_.conditions.size() * params_.viewpoints.size());
    for (auto& v : views_) v = std::make_unique<ViewSlot>();
  }

  const std::vector<std::string>& TrialIds() const override { return ids_; }
  const kit::RowSchema* RowFields() const override { return &p15::Rows().schema; }
  std::optional<std::vector<std::string>> MetricNames() const override { return p15::NovelMetricNames(params_); }

  std::vector<ResultRow> RunTrial(size_t index, WorkerContext& context) const override {
    const p15::NovelRows& f = p15::Rows();
    const Test& test = tests_[index];
    kit::TrialRows rows(ids_[index], {{f.common.truth.key(), test.object},
                                      {f.condition.key(), params_.conditions[test.condition].name}});
    const Result<const ClassifierSet*> trained = Trained(context);
    Cloud::Ptr cluster;
    std::string skipped;  // why the trial is skipped; "" when it is not
    const Status ready = trained.ok() ? FindCluster(context, test, &cluster, &skipped) : trained.status();
    for (size_t m = 0; m < params_.methods.size(); ++m) {
      const auto& method = params_.methods[m];
      ResultRow row = rows.Start(method.label);
      f.entry.Set(method, &row);
      if (!ready.ok() || !skipped.empty()) {
        if (ready.ok()) kit::MarkSkipped(&row, skipped);
        else kit::MarkFailed(&row, ready);
        rows.Add(std::move(row));
        continue;
      }
      Sample sample;
      sample.id = ids_[index];
      sample.cloud = cluster;
      sample.seed = StreamSeed(spec_.seed, ids_[index], "method");
      f.common.points.Set(&row, cluster->size());
      const TimedClassification c = ClassifyTimed(*(**trained)[m], sample);
      kit::RecordOutcome(f.common, c, test.object, &row);
      rows.Add(std::move(row));
    }
    return rows.Take();
  }

  Status Aggregate(const std::vector<ResultRow>& rows, reports::ExperimentReport* report) const override {
    PB_RETURN_IF_ERROR(p15::AggregateNovelViews(rows, {&spec_, &params_, &objects_, &notes_}, report));
    if (params_.database.folder) kit::AddMeshFolderReport(*params_.database.folder, report);
    return Status::Ok();
  }

 private:
  struct Test {
    size_t condition, viewpoint;
    std::string object;
  };
  struct ViewSlot {
    std::mutex mutex;
    bool done = false;
    p15::SegmentedView view;
  };

  const p15::DatabaseObject* Find(const std::string& id) const {
    for (const auto& o : objects_) {
      if (o.id == id) return &o;
    }
    return nullptr;
  }

  // The test object's cluster in its view; *skipped says why there is none to test (absent from the
  // database, or hidden in the view), and a segmentation failure or a missing cluster is the status.
  Status FindCluster(WorkerContext& context, const Test& test, Cloud::Ptr* cluster, std::string* skipped) const {
    if (Find(test.object) == nullptr) {
      *skipped = "real data absent: the object is a YCB object and the YCB data is not installed";
      return Status::Ok();
    }
    const p15::SegmentedView* view = Segmented(context, test.condition, test.viewpoint);
    if (!view->status.ok()) return view->status;
    const auto pixels = view->visible_pixels.find(test.object);
    const int visible = pixels == view->visible_pixels.end() ? 0 : pixels->second;
    const double area = double(params_.width) * params_.height / (640.0 * 480.0);
    if (visible < params_.segmentation.min_visible_pixels * area) {
      *skipped = "object (almost) hidden in this view: below segmentation.min_visible_pixels";
      return Status::Ok();
    }
    auto it = view->clusters.find(test.object);
    if (it == view->clusters.end()) {
      return Status(StatusCode::kNotFound,
                    "object not segmented as a cluster of its own (visible pixels: " + std::to_string(visible) + ")");
    }
    *cluster = it->second;
    return Status::Ok();
  }

  // Every method trained once on all turntable views of the database.
  Result<const ClassifierSet*> Trained(WorkerContext& context) const {
    return trained_.Get("all", [&] { return TrainingSamples(context); }, "", context.stop());
  }

  Result<std::vector<LabeledSample>> TrainingSamples(WorkerContext& context) const {
    std::vector<LabeledSample> training;
    for (int k = 0; k < params_.turntable.ViewCount(); ++k) {
      for (const auto& o : objects_) {
        char id[200];
        std::snprintf(id, sizeof(id), "angle_deg=%03d/object=%s",
                      static_cast<int>(std::lround(k * params_.turntable.step_deg)), o.id.c_str());
        PB_RETURN_IF_ERROR(context.stop().Check("rendering the turntable views"));
        auto cloud = p15::RenderTurntableView(context, o, params_.turntable, k, spec_.seed, id);
        if (!cloud.ok()) return cloud.status().WithContext(id);
        LabeledSample s;
        s.sample.id = id;
        s.sample.cloud = *cloud;
        s.sample.seed = StreamSeed(spec_.seed, id, "method");
        s.label = o.id;
        training.push_back(std::move(s));
      }
    }
    if (cache_) PB_RETURN_IF_ERROR(cache_->Prefetch(training, p15::FeatureParamsOf(params_.methods), 2, context.stop()));
    return training;
  }

  // The segmented view of condition c from viewpoint v, made by the first trial that needs it.
  const p15::SegmentedView* Segmented(WorkerContext& context, size_t c, size_t v) const {
    ViewSlot& slot = *views_[c * params_.viewpoints.size() + v];
    std::lock_guard<std::mutex> lock(slot.mutex);
    if (!slot.done) {
      slot.done = true;
      slot.view = p15::MakeSegmentedView(context, {&params_, &objects_, spec_.seed}, c, v);
    }
    return &slot.view;
  }

  ExperimentSpec spec_;
  p15::NovelParams params_;
  std::vector<p15::DatabaseObject> objects_;
  std::vector<std::string> notes_;
  std::shared_ptr<const Registries> methods_;    // the run's method registries
  std::shared_ptr<p15::DescriptorCache> cache_;  // null when descriptor_cache: false
  TrainedClassifierSets trained_;                // one set, "all": every turntable view
  std::vector<Test> tests_;
  std::vector<std::string> ids_;
  std::vector<std::unique_ptr<ViewSlot>> views_;
};

}  // namespace

Result<std::unique_ptr<PlannedExperiment>> PlanP15NovelViews(const ExperimentSpec& spec, const FamilyContext& context) {
  p15::NovelParams params;
  PB_RETURN_IF_ERROR(p15::ReadNovelParams(spec, *context.methods, &params));
  std::vector<std::string> notes;
  PB_ASSIGN_OR_RETURN(auto objects, p15::BuildDatabase(params.database, spec.seed, &notes));
  return std::unique_ptr<PlannedExperiment>(
      new NovelViews(context.methods, spec, std::move(params), std::move(objects), std::move(notes)));
}

}  // namespace perceptbench::experiments
