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
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <set>
#include <thread>

#include "datasets/core/rng.h"
#include "experiments/families/p15_vosch/p15_common.h"
#include "experiments/families/p15_vosch/p15_database.h"
#include "experiments/families/p15_vosch/p15_descriptor_cache.h"
#include "experiments/families/p15_vosch/p15_families.h"

namespace perceptbench::experiments {
namespace {

using reports::ResultRow;
using Clock = std::chrono::steady_clock;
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

class Turntable final : public PlannedExperiment {
 public:
  Turntable(std::shared_ptr<const Registries> methods, const ExperimentSpec& spec, TurntableParams params,
            std::vector<p15::DatabaseObject> objects, std::vector<std::string> notes)
      : spec_(spec), params_(std::move(params)), objects_(std::move(objects)), notes_(std::move(notes)) {
    methods_ = std::move(methods);
    if (params_.descriptor_cache) cache_ = std::make_shared<p15::DescriptorCache>();
    views_ = params_.turntable.ViewCount();
    for (int k = 0; k < views_; ++k) {
      for (size_t o = 0; o < objects_.size(); ++o) {
        char id[200];
        std::snprintf(id, sizeof(id), "angle_deg=%03d/object=%s", static_cast<int>(std::lround(k * params_.turntable.step_deg)),
                      objects_[o].id.c_str());
        index_of_[id] = ids_.size();
        ids_.push_back(id);
      }
    }
    folds_.resize(params_.leave_out == "view" ? ids_.size() : params_.leave_out == "angle" ? views_ : 0);
    for (size_t f = 0; f < folds_.size(); ++f) {
      folds_[f] = std::make_unique<Fold>();
      folds_[f]->pending_trials = params_.leave_out == "view" ? 1 : objects_.size();
    }
  }

  const std::vector<std::string>& TrialIds() const override { return ids_; }

  std::vector<ResultRow> RunTrial(size_t index, WorkerContext& context) const override {
    const size_t object = index % objects_.size();
    std::vector<ResultRow> rows;
    Status ready = EnsureViews(context);
    const Fold* all = ready.ok() ? TrainedFold(&full_, -1, &ready) : nullptr;
    Fold* fold = nullptr;
    const int angle = static_cast<int>(index / objects_.size());
    if (ready.ok() && !folds_.empty() && angle % params_.loo_angle_stride == 0) {
      const size_t f = params_.leave_out == "view" ? index : index / objects_.size();
      fold = TrainedFold(folds_[f].get(), static_cast<int>(f), &ready);
    }
    for (size_t m = 0; m < params_.methods.size(); ++m) {
      const auto& method = params_.methods[m];
      ResultRow row;
      row.trial_id = ids_[index];
      row.method = method.label;
      row.labels["truth"] = objects_[object].id;
      row.labels["descriptor"] = method.descriptor;
      row.labels["classifier"] = method.classifier;
      if (!ready.ok()) {
        row.status = reports::RowStatus::kFailed;
        row.message = ready.message();
        rows.push_back(row);
        continue;
      }
      Sample sample = samples_[index].sample;
      sample.seed = StreamSeed(spec_.seed, ids_[index], "method");
      row.values["points"] = sample.cloud->size();
      auto classify = [&](const Fold& f, const std::string& key) {
        const auto t0 = Clock::now();
        const ClassificationResult result = f.methods[m]->Classify(sample);
        row.timings_ms["classify_" + key] = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
        for (const auto& stage : result.times.stages) row.timings_ms["stage." + stage.stage] = stage.ms;
        if (!result.status.ok()) {
          row.status = reports::RowStatus::kFailed;
          row.message = key + ": " + result.status.message();
          return;
        }
        row.labels["predicted_" + key] = result.TopLabel();
        row.values["correct_" + key] = result.TopLabel() == objects_[object].id ? 1.0 : 0.0;
      };
      classify(*all, "train");
      if (fold) classify(*fold, "loo");
      // "predicted" / "correct": the leave-one-out outcome when there is one, else the training one.
      const std::string key = fold ? "loo" : "train";
      if (row.labels.count("predicted_" + key)) row.labels["predicted"] = row.labels["predicted_" + key];
      if (row.values.count("correct_" + key)) row.values["correct"] = row.values["correct_" + key];
      rows.push_back(row);
    }
    if (fold) ReleaseWhenDone(fold);
    return rows;
  }

  Status Aggregate(const std::vector<ResultRow>& rows, reports::ExperimentReport* report) const override {
    std::vector<std::string> labels;
    for (const auto& o : objects_) labels.push_back(o.id);
    auto acc = [&](const std::string& method, const std::string& key) {
      int n = 0, correct = 0;
      for (const auto& r : rows) {
        if (r.method != method) continue;
        if (key == "loo" && !LooEvaluated(r.trial_id)) continue;
        ++n;
        auto it = r.values.find("correct_" + key);
        correct += r.status == reports::RowStatus::kOk && it != r.values.end() && it->second == 1.0;
      }
      return n ? 100.0 * correct / n : NAN;
    };
    // Table II layout: classifiers as rows, descriptors as columns, "train (leave-one-out)" per cell.
    std::vector<std::string> descriptors, classifiers;
    for (const auto& m : params_.methods) {
      if (std::find(descriptors.begin(), descriptors.end(), m.descriptor) == descriptors.end()) descriptors.push_back(m.descriptor);
      if (std::find(classifiers.begin(), classifiers.end(), m.classifier) == classifiers.end()) classifiers.push_back(m.classifier);
    }
    reports::Table table{"table2", "Table II: accuracy (%) on the training data and, in parentheses, leave-one-out (leave_out: " +
                                       params_.leave_out + ", every " + std::to_string(params_.loo_angle_stride) +
                                       ". angle)",
                         {"classifier"}, {}};
    for (const auto& d : descriptors) table.columns.push_back(d);
    for (const auto& c : classifiers) {
      std::vector<std::string> line = {c};
      for (const auto& d : descriptors) {
        std::string cell = "-";
        for (const auto& m : params_.methods) {
          if (m.descriptor != d || m.classifier != c) continue;
          cell = p15::Fixed(acc(m.label, "train"), 2);
          if (!folds_.empty()) cell += " (" + p15::Fixed(acc(m.label, "loo"), 2) + ")";
        }
        line.push_back(cell);
      }
      table.rows.push_back(line);
    }
    report->tables.push_back(std::move(table));
    for (const auto& m : params_.methods) {
      const double train = acc(m.label, "train");
      if (std::isfinite(train)) p15::AddPctMetric("train_accuracy_pct/" + m.label, train, report);
      if (!folds_.empty()) {
        const double loo = acc(m.label, "loo");
        if (std::isfinite(loo)) p15::AddPctMetric("loo_accuracy_pct/" + m.label, loo, report);
      }
      report->confusion_matrices.push_back(p15::MakeConfusion(
          "confusion_" + m.label,
          "Confusion matrix, " + m.label + (folds_.empty() ? " (training data)" : " (leave-one-out)") + "; rows: truth",
          labels, rows, m.label, [](const ResultRow&) { return true; }));
    }
    // The database as built, with points per view (paper Table I: 4632 on average).
    reports::Table db{"database", "Database objects (mean points per view over the turntable views)", {"object", "source", "mean points"}, {}};
    double total_points = 0;
    int total_views = 0;
    for (const auto& o : objects_) {
      double sum = 0;
      int n = 0;
      for (const auto& r : rows) {
        if (r.method != params_.methods.front().label || r.labels.at("truth") != o.id || !r.values.count("points")) continue;
        sum += r.values.at("points");
        ++n;
      }
      total_points += sum;
      total_views += n;
      db.rows.push_back({o.id, o.source, n ? p15::Fixed(sum / n, 0) : "n/a"});
    }
    for (const auto& note : notes_) db.rows.push_back({"(note)", note, ""});
    report->tables.push_back(std::move(db));
    if (total_views) {
      reports::Metric m;
      m.name = "mean_points_per_view";
      m.value = total_points / total_views;
      m.direction = reports::Direction::kHigherIsBetter;
      report->metrics.push_back(m);
    }
    return Status::Ok();
  }

 private:
  struct Fold {
    std::mutex mutex;
    bool done = false;
    Status status;
    std::vector<std::unique_ptr<ObjectClassifier>> methods;
    // Trials still to classify with this fold's models; at 0 the models are freed, so at most the
    // folds in use hold models (the run's memory peak is the descriptor cache's training rows, see
    // p15_descriptor_cache.h, not the models). A resumed run skips finished trials, so a fold begun
    // before the interruption keeps its models to the end.
    std::atomic<size_t> pending_trials{0};
  };

  // Called by every trial that classified with `fold`: the last one frees the fold's models.
  static void ReleaseWhenDone(Fold* fold) {
    if (fold->pending_trials.fetch_sub(1) != 1) return;
    std::lock_guard<std::mutex> lock(fold->mutex);
    fold->methods.clear();
    fold->methods.shrink_to_fit();
  }

  // Whether the trial with this id gets a leave-one-out classification.
  bool LooEvaluated(const std::string& trial_id) const {
    if (folds_.empty()) return false;
    auto it = index_of_.find(trial_id);
    if (it == index_of_.end()) return false;
    return static_cast<int>(it->second / objects_.size()) % params_.loo_angle_stride == 0;
  }

  // Renders every view once (the first worker; the others wait): the training set of every model.
  Status EnsureViews(WorkerContext& context) const {
    std::lock_guard<std::mutex> lock(views_mutex_);
    if (views_done_) return views_status_;
    views_done_ = true;
    samples_.resize(ids_.size());
    for (size_t i = 0; i < ids_.size(); ++i) {
      const size_t o = i % objects_.size();
      const int k = static_cast<int>(i / objects_.size());
      auto cloud = p15::RenderTurntableView(context, objects_[o], params_.turntable, k, spec_.seed, ids_[i]);
      if (!cloud.ok()) return views_status_ = cloud.status().WithContext(ids_[i]);
      if ((*cloud)->empty()) return views_status_ = InvalidInput(ids_[i] + ": the object is not in view");
      samples_[i].sample.id = ids_[i];
      samples_[i].sample.cloud = *cloud;
      samples_[i].sample.seed = StreamSeed(spec_.seed, ids_[i], "method");
      samples_[i].label = objects_[o].id;
    }
    if (cache_) cache_->Prefetch(samples_, p15::FeatureParamsOf(params_.methods), kPrefetchThreads);
    return views_status_ = Status::Ok();
  }

  // Trains `fold` once: fold -1 = every view; else without the fold's views.
  Fold* TrainedFold(Fold* fold, int f, Status* status) const {
    std::lock_guard<std::mutex> lock(fold->mutex);
    if (!fold->done) {
      fold->done = true;
      std::vector<LabeledSample> training;
      for (size_t i = 0; i < samples_.size(); ++i) {
        const bool held_out = f >= 0 && (params_.leave_out == "view" ? static_cast<int>(i) == f
                                                                       : static_cast<int>(i / objects_.size()) == f);
        if (!held_out) training.push_back(samples_[i]);
      }
      std::vector<std::unique_ptr<ObjectClassifier>> methods;
      for (const auto& m : params_.methods) {
        auto made = p15::CreateMethod(m, *methods_, cache_);
        if (!made.ok()) {
          fold->status = made.status();
          break;
        }
        methods.push_back(std::move(made).value());
      }
      if (fold->status.ok()) {
        // Methods train independently (the descriptor cache is thread-safe); the first failure in
        // method order is reported.
        std::vector<Status> trained(methods.size());
        std::atomic<size_t> next{0};
        auto work = [&]() {
          for (size_t k = next++; k < methods.size(); k = next++) trained[k] = methods[k]->Train(training);
        };
        std::vector<std::thread> pool;
        for (int t = 1; t < std::min<int>(params_.training_threads, static_cast<int>(methods.size())); ++t) {
          pool.emplace_back(work);
        }
        work();
        for (auto& t : pool) t.join();
        for (size_t k = 0; k < methods.size() && fold->status.ok(); ++k) {
          if (!trained[k].ok()) {
            fold->status = trained[k].WithContext("training " + params_.methods[k].label +
                                                  (f >= 0 ? " (fold " + std::to_string(f) + ")" : ""));
          }
        }
        if (fold->status.ok()) fold->methods = std::move(methods);
      }
    }
    *status = fold->status;
    return fold;
  }

  ExperimentSpec spec_;
  TurntableParams params_;
  std::vector<p15::DatabaseObject> objects_;
  std::vector<std::string> notes_;
  std::shared_ptr<const Registries> methods_;    // the run's method registries
  std::shared_ptr<p15::DescriptorCache> cache_;  // null when descriptor_cache: false
  int views_ = 0;
  std::vector<std::string> ids_;
  std::map<std::string, size_t> index_of_;
  mutable std::mutex views_mutex_;
  mutable bool views_done_ = false;
  mutable Status views_status_;
  mutable std::vector<LabeledSample> samples_;
  mutable Fold full_;
  std::vector<std::unique_ptr<Fold>> folds_;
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
