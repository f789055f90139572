// Family p15_descriptor_timing (paper p15 Table I and Sec. III): descriptor estimation time per point
// and per object on the synthetic set (whole-shape clouds, Fig. 4's objects) and on the real-like set
// (turntable views of the database, Table II's), and classification time against the database's
// classes (paper: LSM 0.1 ms, SVM < 50 ms for 63 objects).
//
// Every method is trained once on the turntable views; each trial classifies one cloud and records the
// method's own stage times (StageTimes "descriptor" and "classify" for the p15 classifiers; a method
// without those stages reports its whole Classify call as both). Times are wall clock on this machine,
// one trial at a time per worker thread: run with --threads 1 for uncontended numbers.
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>

#include "datasets/core/rng.h"
#include "experiments/evaluators/timing_stats.h"
#include "experiments/families/kit/mesh_folder_dataset.h"
#include "experiments/families/kit/metric_sink.h"
#include "experiments/families/kit/row_index.h"
#include "experiments/families/kit/trained_classifiers.h"
#include "experiments/families/kit/trial_rows.h"
#include "experiments/families/p15_vosch/p15_common.h"
#include "experiments/families/p15_vosch/p15_descriptor_cache.h"
#include "experiments/families/p15_vosch/p15_database.h"
#include "experiments/families/p15_vosch/p15_families.h"
#include "experiments/families/p15_vosch/p15_synthetic.h"

namespace perceptbench::experiments {
namespace {

using reports::ResultRow;

// Every column of the family's rows.
struct TimingRows {
  TimingRows()
      : set(schema.Label("set", "synthetic (Fig. 4's whole shapes) | real (turntable views)")),
        points(schema.Value("points", "points", "points of the classified cloud")),
        total(schema.Timing("total", "wall time of Classify()")),
        descriptor(schema.Timing("descriptor", "the method's descriptor stage (total where it reports none)")),
        classify(schema.Timing("classify", "the method's classify stage (total where it reports none)")) {}
  kit::RowSchema schema;
  kit::LabelField set;
  kit::ValueField points;
  kit::TimingField total, descriptor, classify;
};

const TimingRows& Rows() {
  static const TimingRows kRows;
  return kRows;
}

struct TimingParams {
  int synthetic_points = 19124;  // paper Table I: 19124 points per synthetic object on average
  int synthetic_examples = 1;    // clouds per synthetic object (49 objects)
  p15::DatabaseSpec database;
  p15::TurntableSpec turntable;
  int real_view_stride = 1;      // time every n-th turntable view of each object (all are trained on)
  std::string descriptor_stage = "descriptor";
  std::string classify_stage = "classify";
  std::vector<p15::MethodEntry> methods;
};

Status ReadParams(const ExperimentSpec& spec, const Registries& registries, TimingParams* p) {
  const ConfigNode& root = spec.root;
  if (auto s = root.OptionalChild("synthetic")) {
    PB_RETURN_IF_ERROR(s->Read("points_per_object", &p->synthetic_points, 100, 1000000));
    PB_RETURN_IF_ERROR(s->Read("examples_per_object", &p->synthetic_examples, 0, 100));
  }
  PB_ASSIGN_OR_RETURN(ConfigNode database, root.Child("database"));
  PB_RETURN_IF_ERROR(p15::ReadDatabaseSpec(database, &p->database));
  if (auto t = root.OptionalChild("turntable")) PB_RETURN_IF_ERROR(p15::ReadTurntableSpec(*t, &p->turntable));
  if (auto t = root.OptionalChild("timing")) {
    PB_RETURN_IF_ERROR(t->Read("real_view_stride", &p->real_view_stride, 1, 360));
    PB_RETURN_IF_ERROR(t->Read("descriptor_stage", &p->descriptor_stage));
    PB_RETURN_IF_ERROR(t->Read("classify_stage", &p->classify_stage));
  }
  PB_ASSIGN_OR_RETURN(ConfigNode methods, root.Child("methods"));
  PB_ASSIGN_OR_RETURN(p->methods, p15::ReadMethods(methods, registries));
  return Status::Ok();
}

// The metrics AddTimes reports per (method, set): "<metric>/<method>/<set>".
constexpr const char* kTimesMetrics[] = {"t_point_us", "t_object_s", "classify_ms", "mean_points"};

class DescriptorTiming final : public PlannedExperiment {
 public:
  DescriptorTiming(std::shared_ptr<const Registries> methods, const ExperimentSpec& spec, TimingParams params,
                   std::vector<p15::DatabaseObject> objects)
      : spec_(spec),
        params_(std::move(params)),
        objects_(std::move(objects)),
        methods_(std::move(methods)),
        trained_(p15::Labels(params_.methods), MethodsFromSpecs(methods_->classifiers, params_.methods)) {
    for (const auto& shape : p15::SyntheticShapes()) {
      for (const auto& colour : p15::SyntheticColours()) {
        for (int e = 0; e < params_.synthetic_examples; ++e) {
          tests_.push_back({true, shape, colour.rgb, 0, 0});
          ids_.push_back("set=synthetic/object=" + shape + "_" + colour.name + "/example=" + std::to_string(e));
        }
      }
    }
    for (int k = 0; k < params_.turntable.ViewCount(); k += params_.real_view_stride) {
      for (size_t o = 0; o < objects_.size(); ++o) {
        tests_.push_back({false, "", {}, o, k});
        ids_.push_back("set=real/angle_deg=" + std::to_string(static_cast<int>(std::lround(k * params_.turntable.step_deg))) +
                       "/object=" + objects_[o].id);
      }
    }
  }

  const std::vector<std::string>& TrialIds() const override { return ids_; }

  const kit::RowSchema* RowFields() const override { return &Rows().schema; }
  std::optional<std::vector<std::string>> MetricNames() const override {
    std::vector<std::string> names;
    for (const auto& m : params_.methods) {
      for (const char* set : {"synthetic", "real"}) {
        for (const char* metric : kTimesMetrics) names.push_back(std::string(metric) + "/" + m.label + "/" + set);
      }
    }
    return names;
  }

  std::vector<ResultRow> RunTrial(size_t index, WorkerContext& context) const override {
    const TimingRows& f = Rows();
    const Test& test = tests_[index];
    kit::TrialRows rows(ids_[index], {{f.set.key(), test.synthetic ? "synthetic" : "real"}});
    const Result<const ClassifierSet*> trained = Trained(context);
    const Result<p15::Cloud::Ptr> cloud = !trained.ok()  ? Result<p15::Cloud::Ptr>(trained.status())
                                          : test.synthetic ? Synthetic(test, ids_[index])
                                                           : Real(context, test);
    if (!cloud.ok()) return rows.FailAll(p15::Labels(params_.methods), cloud.status());
    for (size_t m = 0; m < params_.methods.size(); ++m) {
      ResultRow row = rows.Start(params_.methods[m].label);
      Sample sample;
      sample.id = ids_[index];
      sample.cloud = *cloud;
      sample.seed = StreamSeed(spec_.seed, ids_[index], "method");
      const TimedClassification c = ClassifyTimed(*(**trained)[m], sample);
      const StageTimes& times = c.result.times;
      f.points.Set(&row, sample.cloud->size());
      f.total.Set(&row, c.classify_ms);
      f.descriptor.Set(&row, times.Has(params_.descriptor_stage) ? times.Get(params_.descriptor_stage) : c.classify_ms);
      f.classify.Set(&row, times.Has(params_.classify_stage) ? times.Get(params_.classify_stage) : c.classify_ms);
      if (!c.ok()) kit::MarkFailed(&row, c.result.status);
      rows.Add(std::move(row));
    }
    return rows.Take();
  }

  Status Aggregate(const std::vector<ResultRow>& rows, reports::ExperimentReport* report) const override {
    const kit::RowIndex index(rows, &Rows().set);
    kit::MetricSink sink(report);
    reports::Table table{"table1", "Table I: descriptor estimation time (this machine) and classification time",
                         {"method", "set", "views", "mean points", "t_point (us)", "t_object (s, median)",
                          "classify (ms, median)"},
                         {}};
    for (const auto& m : params_.methods) {
      for (const std::string set : {"synthetic", "real"}) AddTimes(m.label, set, index.Ok(m.label, set), &table, &sink);
    }
    report->tables.push_back(std::move(table));
    if (params_.database.folder) kit::AddMeshFolderReport(*params_.database.folder, report);
    return Status::Ok();
  }

 private:
  // One line of Table I and its metrics, over the ok rows of one method and set.
  static void AddTimes(const std::string& label, const std::string& set, const kit::RowRefs& ok, reports::Table* table,
                       kit::MetricSink* sink) {
    const TimingRows& f = Rows();
    std::vector<double> desc_ms, per_point_us, classify_ms;
    double points = 0;
    for (const ResultRow* r : ok) {
      const double n = *f.points.Get(*r);
      points += n;
      desc_ms.push_back(*f.descriptor.Get(*r));
      per_point_us.push_back(1000.0 * desc_ms.back() / std::max(1.0, n));
      classify_ms.push_back(*f.classify.Get(*r));
    }
    if (desc_ms.empty()) return;
    // t_point as the paper: the average time per point = total time / total points.
    double total_ms = 0;
    for (double d : desc_ms) total_ms += d;
    const double t_point_us = 1000.0 * total_ms / std::max(1.0, points);
    const double t_object_s = evaluators::Median(desc_ms) / 1000.0;
    const double classify = evaluators::Median(classify_ms);
    table->rows.push_back({label, set, std::to_string(desc_ms.size()), p15::Fixed(points / desc_ms.size(), 0),
                           p15::Fixed(t_point_us, 2), p15::Fixed(t_object_s, 4), p15::Fixed(classify, 4)});
    sink->AddTiming("t_point_us/" + label + "/" + set, t_point_us, per_point_us);
    std::vector<double> desc_s;
    for (double d : desc_ms) desc_s.push_back(d / 1000.0);
    sink->AddTiming("t_object_s/" + label + "/" + set, t_object_s, desc_s);
    sink->AddTiming("classify_ms/" + label + "/" + set, classify, classify_ms);
    sink->Add("mean_points/" + label + "/" + set, points / desc_ms.size(), reports::Direction::kHigherIsBetter);
  }

  struct Test {
    bool synthetic;
    std::string shape;
    std::array<uint8_t, 3> rgb;
    size_t object;
    int view;
  };

  Result<p15::Cloud::Ptr> Synthetic(const Test& test, const std::string& id) const {
    PB_ASSIGN_OR_RETURN(auto points, p15::SampleShapeSurface(test.shape, params_.synthetic_points,
                                                             StreamSeed(spec_.seed, id, "surface_sampling")));
    return p15::ColouredCloud(points, test.rgb, 1.0f);  // 1 m in front of the sensor
  }

  Result<p15::Cloud::Ptr> Real(WorkerContext& context, const Test& test) const {
    return p15::RenderTurntableView(context, objects_[test.object], params_.turntable, test.view, spec_.seed, TrainId(test.object, test.view));
  }

  std::string TrainId(size_t o, int k) const {
    return "angle_deg=" + std::to_string(static_cast<int>(std::lround(k * params_.turntable.step_deg))) + "/object=" + objects_[o].id;
  }

  // Every method trained once on every turntable view of the database.
  Result<const ClassifierSet*> Trained(WorkerContext& context) const {
    return trained_.Get("all", [&] { return TrainingSamples(context); }, "", context.stop());
  }

  Result<std::vector<LabeledSample>> TrainingSamples(WorkerContext& context) const {
    std::vector<LabeledSample> training;
    for (int k = 0; k < params_.turntable.ViewCount(); ++k) {
      for (size_t o = 0; o < objects_.size(); ++o) {
        const std::string id = TrainId(o, k);
        PB_RETURN_IF_ERROR(context.stop().Check("rendering the turntable views"));
        auto cloud = p15::RenderTurntableView(context, objects_[o], params_.turntable, k, spec_.seed, id);
        if (!cloud.ok()) return cloud.status().WithContext(id);
        LabeledSample s;
        s.sample.id = id;
        s.sample.cloud = *cloud;
        s.label = objects_[o].id;
        training.push_back(std::move(s));
      }
    }
    return training;
  }

  ExperimentSpec spec_;
  TimingParams params_;
  std::vector<p15::DatabaseObject> objects_;
  std::shared_ptr<const Registries> methods_;  // the run's method registries
  TrainedClassifierSets trained_;              // one set, "all": every turntable view
  std::vector<Test> tests_;
  std::vector<std::string> ids_;
};

}  // namespace

Result<std::unique_ptr<PlannedExperiment>> PlanP15DescriptorTiming(const ExperimentSpec& spec,
                                                                   const FamilyContext& context) {
  const Registries& registries = *context.methods;
  TimingParams params;
  PB_RETURN_IF_ERROR(ReadParams(spec, registries, &params));
  std::vector<std::string> notes;
  PB_ASSIGN_OR_RETURN(auto objects, p15::BuildDatabase(params.database, spec.seed, &notes));
  return std::unique_ptr<PlannedExperiment>(
      new DescriptorTiming(context.methods, spec, std::move(params), std::move(objects)));
}

}  // namespace perceptbench::experiments
