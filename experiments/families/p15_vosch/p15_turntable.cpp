// Family p15_turntable (paper p15 Sec. VI-C2, Table II): every object of the database on a turntable,
// one partial Kinect view every 15 degrees. Two accuracies per method: on the training data with the
// model trained on all views ("model accuracy of the training data"), and leave-one-out ("correctly
// classified views using the model constructed using the remaining views").
//
// Leave-one-out groups (protocol.leave_out):
//   view   the paper's: one model per held-out view (views x methods trainings; exact, slow);
//   angle  one model per turntable angle, trained on the other angles of every object (24 models):
//          for the held-out view's own object the training set is exactly the paper's (its other 23
//          views); the other objects each lack their view at that angle too. The default, because the
//          paper's 1512 retrainings of 8 methods do not fit the nightly budget.
//   none   training accuracy only.
// Trials are ordered angle-major, so with leave_out: angle each fold model is trained once and used by
// the trials that follow.
#include <atomic>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>

#include "datasets/core/rng.h"
#include "experiments/families/kit/mesh_folder_dataset.h"
#include "experiments/families/kit/metric_sink.h"
#include "experiments/families/kit/row_index.h"
#include "experiments/families/kit/trial_rows.h"
#include "experiments/families/method_specs.h"
#include "experiments/families/p15_vosch/p15_common.h"
#include "experiments/families/p15_vosch/p15_database.h"
#include "experiments/families/p15_vosch/p15_descriptor_cache.h"
#include "experiments/families/p15_vosch/p15_families.h"
#include "experiments/families/p15_vosch/p15_rows.h"

namespace perceptbench::experiments {
namespace {

using reports::ResultRow;
// Threads that voxelise the rendered views up front (the other trial workers wait for them anyway).
constexpr int kPrefetchThreads = 2;

struct TurntableParams {
  p15::DatabaseSpec database;
  p15::TurntableSpec turntable;
  std::string leave_out = "angle";  // view | angle | none (see the file comment)
  // Leave-one-out is evaluated for the views at every loo_angle_stride-th turntable angle only (1 =
  // all; 6 = 0, 90, 180, 270 degrees): an unbiased subsample of the same leave-one-out estimate that
  // costs 1/stride of the retraining. Training accuracy always uses every view. Not in the paper.
  int loo_angle_stride = 1;
  // Compute each view's descriptors once per run and share them between the methods, the training
  // model and every leave-one-out fold (p15_descriptor_cache.h; identical results, tested).
  bool descriptor_cache = true;
  // Threads that train one model's methods side by side (each method trains on one thread; results
  // do not depend on the count, tested). Training is nearly all of a Table II run, and one fold trains
  // at a time while the other trial workers wait for it, so this is what uses the second core.
  // 2 = this machine's cores; costs memory: two LSM trainings hold their subdivision matrices at once.
  int training_threads = 2;
  std::vector<p15::MethodEntry> methods;
};

Status ReadParams(const ExperimentSpec& spec, const Registries& registries, TurntableParams* p) {
  const ConfigNode& root = spec.root;
  PB_ASSIGN_OR_RETURN(ConfigNode database, root.Child("database"));
  PB_RETURN_IF_ERROR(p15::ReadDatabaseSpec(database, &p->database));
  if (auto t = root.OptionalChild("turntable")) PB_RETURN_IF_ERROR(p15::ReadTurntableSpec(*t, &p->turntable));
  if (auto protocol = root.OptionalChild("protocol")) {
    PB_RETURN_IF_ERROR(protocol->Read("leave_out", &p->leave_out));
    if (p->leave_out != "view" && p->leave_out != "angle" && p->leave_out != "none") {
      return protocol->Child("leave_out").value().Error("expected view, angle or none");
    }
    PB_RETURN_IF_ERROR(protocol->Read("loo_angle_stride", &p->loo_angle_stride, 1, 360));
  }
  PB_RETURN_IF_ERROR(root.Read("descriptor_cache", &p->descriptor_cache));
  PB_RETURN_IF_ERROR(root.Read("training_threads", &p->training_threads, 1, 64));
  PB_ASSIGN_OR_RETURN(ConfigNode methods, root.Child("methods"));
  PB_ASSIGN_OR_RETURN(p->methods, p15::ReadMethods(methods, registries));
  return Status::Ok();
}

// The columns of one of a row's two classifications: "train" (the model of every view) or "loo"
// (the model without the trial's fold).
struct OutcomeFields {
  OutcomeFields(kit::RowSchema* schema, const std::string& key)
      : predicted(schema->Label("predicted_" + key, "top-ranked object id, " + key + " model")),
        correct(schema->Value("correct_" + key, "", "1 when the " + key + " model's top label is the truth")),
        classify(schema->Timing("classify_" + key, "wall time of Classify(), " + key + " model")) {}
  kit::LabelField predicted;
  kit::ValueField correct;
  kit::TimingField classify;
};

// Every column of the family's rows; `predicted` / `correct` are the leave-one-out outcome where there
// is one, else the training one.
struct TurntableRows {
  TurntableRows()
      : common(&schema, p15::ClassifiedOptions(/*classify=*/false)), entry(&schema), train(&schema, "train"),
        loo(&schema, "loo") {}
  kit::RowSchema schema;
  kit::ClassifiedFields common;
  p15::EntryFields entry;
  OutcomeFields train, loo;
};

const TurntableRows& Rows() {
  static const TurntableRows kRows;
  return kRows;
}

class Turntable final : public PlannedExperiment {
 public:
  Turntable(std::shared_ptr<const Registries> methods, const ExperimentSpec& spec, TurntableParams params,
            std::vector<p15::DatabaseObject> objects, std::vector<std::string> notes)
      : spec_(spec),
        params_(std::move(params)),
        objects_(std::move(objects)),
        notes_(std::move(notes)),
        methods_(std::move(methods)),
        cache_(params_.descriptor_cache ? std::make_shared<p15::DescriptorCache>() : nullptr),
        trained_(p15::Labels(params_.methods),
                 MethodsFromSpecs(methods_->classifiers, params_.methods, p15::HandCache(cache_)),
                 params_.training_threads) {
    const int views = params_.turntable.ViewCount();
    for (int k = 0; k < views; ++k) {
      for (size_t o = 0; o < objects_.size(); ++o) {
        char id[200];
        std::snprintf(id, sizeof(id), "angle_deg=%03d/object=%s", static_cast<int>(std::lround(k * params_.turntable.step_deg)),
                      objects_[o].id.c_str());
        index_of_[id] = ids_.size();
        ids_.push_back(id);
      }
    }
    const size_t folds = params_.leave_out == "view" ? ids_.size() : params_.leave_out == "angle" ? views : 0;
    pending_trials_ = std::vector<std::atomic<size_t>>(folds);
    for (auto& p : pending_trials_) p = params_.leave_out == "view" ? 1 : objects_.size();
  }

  const std::vector<std::string>& TrialIds() const override { return ids_; }
  const kit::RowSchema* RowFields() const override { return &Rows().schema; }
  std::optional<std::vector<std::string>> MetricNames() const override {
    std::vector<std::string> names = {"mean_points_per_view"};  // AddDatabase
    for (const auto& m : params_.methods) {
      names.push_back("train_accuracy_pct/" + m.label);
      if (!pending_trials_.empty()) names.push_back("loo_accuracy_pct/" + m.label);
    }
    return names;
  }

  std::vector<ResultRow> RunTrial(size_t index, WorkerContext& context) const override {
    const TurntableRows& f = Rows();
    const std::string& truth = objects_[index % objects_.size()].id;
    kit::TrialRows rows(ids_[index], {{f.common.truth.key(), truth}});
    Status ready = EnsureViews(context);
    const ClassifierSet* all = nullptr;
    const ClassifierSet* fold = nullptr;
    if (ready.ok()) ready = Get(-1, context.stop(), &all);
    const int f_index = ready.ok() ? FoldOf(index) : -1;
    if (f_index >= 0) ready = Get(f_index, context.stop(), &fold);
    for (size_t m = 0; m < params_.methods.size(); ++m) {
      ResultRow row = rows.Start(params_.methods[m].label);
      f.entry.Set(params_.methods[m], &row);
      if (!ready.ok()) {
        kit::MarkFailed(&row, ready);
        rows.Add(std::move(row));
        continue;
      }
      Sample sample = samples_[index].sample;
      sample.seed = StreamSeed(spec_.seed, ids_[index], "method");
      f.common.points.Set(&row, sample.cloud->size());
      Classify(*(*all)[m], sample, truth, f.train, "train", &row);
      if (fold) Classify(*(*fold)[m], sample, truth, f.loo, "loo", &row);
      const OutcomeFields& outcome = fold ? f.loo : f.train;
      if (outcome.predicted.Has(row)) f.common.predicted.Set(&row, outcome.predicted.Get(row));
      if (const auto correct = outcome.correct.Get(row)) f.common.correct.Set(&row, *correct);
      rows.Add(std::move(row));
    }
    if (f_index >= 0) ReleaseWhenDone(f_index);
    return rows.Take();
  }

  Status Aggregate(const std::vector<ResultRow>& rows, reports::ExperimentReport* report) const override {
    const kit::RowIndex index(rows);
    kit::MetricSink sink(report);
    AddTable2(index, report);
    std::vector<std::string> labels;
    for (const auto& o : objects_) labels.push_back(o.id);
    for (const auto& m : params_.methods) {
      const double train = Accuracy(index, m.label, false);
      if (std::isfinite(train)) sink.Add("train_accuracy_pct/" + m.label, train, reports::Direction::kHigherIsBetter);
      if (!pending_trials_.empty()) {
        const double loo = Accuracy(index, m.label, true);
        if (std::isfinite(loo)) sink.Add("loo_accuracy_pct/" + m.label, loo, reports::Direction::kHigherIsBetter);
      }
      PB_ASSIGN_OR_RETURN(
          reports::ConfusionMatrixFigure fig,
          p15::ConfusionOf("confusion_" + m.label,
                           "Confusion matrix, " + m.label +
                               (pending_trials_.empty() ? " (training data)" : " (leave-one-out)") + "; rows: truth",
                           labels, rows, m.label, Rows().common));
      report->confusion_matrices.push_back(std::move(fig));
    }
    AddDatabase(index, &sink, report);
    if (params_.database.folder) kit::AddMeshFolderReport(*params_.database.folder, report);
    return Status::Ok();
  }

 private:
  // The leave-one-out fold of trial `index`, or -1 when it gets no leave-one-out classification.
  int FoldOf(size_t index) const {
    const int angle = static_cast<int>(index / objects_.size());
    if (pending_trials_.empty() || angle % params_.loo_angle_stride != 0) return -1;
    return params_.leave_out == "view" ? static_cast<int>(index) : angle;
  }

  // Whether the training set of fold `fold` holds view `i` (fold -1: every view).
  bool InFold(int fold, size_t i) const {
    if (fold < 0) return false;
    return params_.leave_out == "view" ? static_cast<int>(i) == fold : static_cast<int>(i / objects_.size()) == fold;
  }

  static std::string Key(int fold) { return fold < 0 ? "all" : "fold=" + std::to_string(fold); }

  // The methods trained without fold `fold`'s views (-1: on every view), trained on first use.
  Status Get(int fold, const StopToken& stop, const ClassifierSet** out) const {
    const auto set = trained_.Get(
        Key(fold),
        [&]() -> Result<std::vector<LabeledSample>> {
          std::vector<LabeledSample> training;
          for (size_t i = 0; i < samples_.size(); ++i) {
            if (!InFold(fold, i)) training.push_back(samples_[i]);
          }
          return training;
        },
        fold >= 0 ? " (fold " + std::to_string(fold) + ")" : "", stop);
    if (!set.ok()) return set.status();
    *out = *set;
    return Status::Ok();
  }

  // Called by every trial of fold `fold`: the last one frees the fold's models, so at most the folds in
  // use hold models (the run's memory peak is the descriptor cache's training rows, see
  // p15_descriptor_cache.h, not the models). A resumed run skips finished trials, so a fold begun
  // before the interruption keeps its models to the end.
  void ReleaseWhenDone(int fold) const {
    if (pending_trials_[fold].fetch_sub(1) == 1) trained_.Release(Key(fold));
  }

  // One classification of the row's sample with one model, into `out`'s columns; a failure marks the
  // row failed with `key` before the method's message.
  static void Classify(const ObjectClassifier& method, const Sample& sample, const std::string& truth,
                       const OutcomeFields& out, const std::string& key, ResultRow* row) {
    const TimedClassification c = ClassifyTimed(method, sample);
    out.classify.Set(row, c.classify_ms);
    kit::RecordStages(Rows().common, c, row);
    if (!c.ok()) {
      kit::MarkFailed(row, c.result.status, key);
      return;
    }
    out.predicted.Set(row, c.result.TopLabel());
    out.correct.Set(row, c.Correct(truth) ? 1.0 : 0.0);
  }

  // Whether the trial with this id gets a leave-one-out classification.
  bool LooEvaluated(const std::string& trial_id) const {
    auto it = index_of_.find(trial_id);
    return it != index_of_.end() && FoldOf(it->second) >= 0;
  }

  // Accuracy (%) of `label` with the training model, or leave-one-out (`loo`, over the evaluated trials).
  double Accuracy(const kit::RowIndex& index, const std::string& label, bool loo) const {
    auto keep = [&](const kit::RowRefs& rows) {
      if (!loo) return rows;
      kit::RowRefs out;
      for (const ResultRow* r : rows) {
        if (LooEvaluated(r->trial_id)) out.push_back(r);
      }
      return out;
    };
    return p15::CountCorrect(keep(index.Ok(label)), keep(index.FailedRows(label)),
                             loo ? Rows().loo.correct : Rows().train.correct)
        .Pct();
  }

  // Table II layout: classifiers as rows, descriptors as columns, "train (leave-one-out)" per cell.
  void AddTable2(const kit::RowIndex& index, reports::ExperimentReport* report) const {
    reports::Table table{"table2", "Table II: accuracy (%) on the training data and, in parentheses, leave-one-out (leave_out: " +
                                       params_.leave_out + ", every " + std::to_string(params_.loo_angle_stride) +
                                       ". angle)",
                         {"classifier"}, {}};
    const std::vector<std::string> descriptors = p15::Descriptors(params_.methods);
    for (const auto& d : descriptors) table.columns.push_back(d);
    for (const auto& c : p15::Classifiers(params_.methods)) {
      std::vector<std::string> line = {c};
      for (const auto& d : descriptors) {
        std::string cell = "-";
        for (const auto& m : params_.methods) {
          if (m.descriptor != d || m.classifier != c) continue;
          cell = p15::Fixed(Accuracy(index, m.label, false), 2);
          if (!pending_trials_.empty()) cell += " (" + p15::Fixed(Accuracy(index, m.label, true), 2) + ")";
        }
        line.push_back(cell);
      }
      table.rows.push_back(line);
    }
    report->tables.push_back(std::move(table));
  }

  // The database as built, with points per view (paper Table I: 4632 on average).
  void AddDatabase(const kit::RowIndex& index, kit::MetricSink* sink, reports::ExperimentReport* report) const {
    const kit::ClassifiedFields& f = Rows().common;
    const std::string& first = params_.methods.front().label;
    const kit::RowRefs rows = p15::Concat(index.Ok(first), index.FailedRows(first));
    reports::Table db{"database", "Database objects (mean points per view over the turntable views)", {"object", "source", "mean points"}, {}};
    double total_points = 0;
    int total_views = 0;
    for (const auto& o : objects_) {
      double sum = 0;
      int n = 0;
      for (const ResultRow* r : kit::Where(rows, f.truth, o.id)) {
        if (const auto points = f.points.Get(*r)) sum += *points, ++n;
      }
      total_points += sum;
      total_views += n;
      db.rows.push_back({o.id, o.source, n ? p15::Fixed(sum / n, 0) : "n/a"});
    }
    for (const auto& note : notes_) db.rows.push_back({"(note)", note, ""});
    report->tables.push_back(std::move(db));
    if (total_views) sink->Add("mean_points_per_view", total_points / total_views, reports::Direction::kHigherIsBetter);
  }

  // Renders every view once (the first worker; the others wait): the training set of every model.
  Status EnsureViews(WorkerContext& context) const {
    return views_once_.Run([&]() -> Status {
      samples_.resize(ids_.size());
      for (size_t i = 0; i < ids_.size(); ++i) {
        const size_t o = i % objects_.size();
        const int k = static_cast<int>(i / objects_.size());
        PB_RETURN_IF_ERROR(context.stop().Check("rendering the turntable views"));
        auto cloud = p15::RenderTurntableView(context, objects_[o], params_.turntable, k, spec_.seed, ids_[i]);
        if (!cloud.ok()) return cloud.status().WithContext(ids_[i]);
        if ((*cloud)->empty()) return InvalidInput(ids_[i] + ": the object is not in view");
        samples_[i].sample.id = ids_[i];
        samples_[i].sample.cloud = *cloud;
        samples_[i].sample.seed = StreamSeed(spec_.seed, ids_[i], "method");
        samples_[i].label = objects_[o].id;
      }
      if (cache_) return cache_->Prefetch(samples_, p15::FeatureParamsOf(params_.methods), kPrefetchThreads, context.stop());
      return Status::Ok();
    }, context.stop());
  }

  ExperimentSpec spec_;
  TurntableParams params_;
  std::vector<p15::DatabaseObject> objects_;
  std::vector<std::string> notes_;
  std::shared_ptr<const Registries> methods_;    // the run's method registries
  std::shared_ptr<p15::DescriptorCache> cache_;  // null when descriptor_cache: false
  // Sets "all" (every view) and "fold=<f>" (without fold f's views); a fold is released after its last trial.
  TrainedClassifierSets trained_;
  std::vector<std::string> ids_;
  std::map<std::string, size_t> index_of_;
  mutable std::vector<std::atomic<size_t>> pending_trials_;  // per fold: trials still to classify with it
  RunOnce views_once_;
  mutable std::vector<LabeledSample> samples_;  // every view, in trial order (filled by EnsureViews)
};

}  // namespace

Result<std::unique_ptr<PlannedExperiment>> PlanP15Turntable(const ExperimentSpec& spec, const FamilyContext& context) {
  const Registries& registries = *context.methods;
  TurntableParams params;
  PB_RETURN_IF_ERROR(ReadParams(spec, registries, &params));
  std::vector<std::string> notes;
  PB_ASSIGN_OR_RETURN(auto objects, p15::BuildDatabase(params.database, spec.seed, &notes));
  if (objects.size() < 2) return spec.root.Child("database").value().Error("fewer than two database objects could be built");
  return std::unique_ptr<PlannedExperiment>(
      new Turntable(context.methods, spec, std::move(params), std::move(objects), std::move(notes)));
}

}  // namespace perceptbench::experiments
