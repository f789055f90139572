// The trials of the p03 family: one per (training condition, field segment) plus one per real cloud;
// each classifies its segment with every method trained on the condition's training set for the
// segment's fold (kit: TrainedClassifierSets keyed "<condition>/<fold>", or "<condition>" for CAD
// templates, which do not depend on the fold).
#include "experiments/families/p03_lidar_templates/p03_lidar_family.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <mutex>
#include <optional>

#include "datasets/clouds/cloud_loader.h"
#include "datasets/core/rng.h"
#include "datasets/real/pcl_test_clouds.h"
#include "experiments/families/kit/trained_classifiers.h"
#include "experiments/families/kit/trial_rows.h"
#include "experiments/families/p03_lidar_templates/p03_family.h"
#include "experiments/protocols/stratified_folds.h"
#include "methods/register_builtin.h"

namespace perceptbench::experiments {
namespace p03 {

P03Rows::P03Rows()
    : common(&schema, {"true class of the segment (one of the seven urban classes)",
                       "top-ranked class; '' when the method failed", "points of the segment handed to the method",
                       /*classify=*/true, /*empty_predicted_on_failure=*/true}),
      fold(schema.Label("fold", "test fold of the segment (0-based; real clouds: 0)")),
      train(schema.Label("train", "training condition: field, cad or cad_gap<g>")),
      segment(schema.Label("segment", "field segment id (<class>_<NNN>) or real cloud name")),
      nearest(schema.Label("nearest", "id of the nearest training sample / template ('' when the method has none)")),
      distance_m(schema.Value("distance_m", "m", "horizontal sensor to object centre distance (field segments)")),
      extent_x_m(schema.Value("extent_x_m", "m", "real clouds: bounding-box extent along x")),
      extent_y_m(schema.Value("extent_y_m", "m", "real clouds: bounding-box extent along y")),
      extent_z_m(schema.Value("extent_z_m", "m", "real clouds: bounding-box extent along z")) {}

const P03Rows& Rows() {
  static const P03Rows kRows;
  return kRows;
}

namespace {

using reports::ResultRow;
using perceptbench::p03::Segment;

// A real outdoor cloud (PCL test data): metres, z up as shipped (car6, lamppost); the ground is taken
// at the lowest point and the sensor placed at the origin of the file's frame.
Result<Sample> LoadRealSample(const RealCloudSpec& spec) {
  PB_ASSIGN_OR_RETURN(LoadedCloud loaded, LoadPclTestCloud(spec.name));
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZRGB>>();
  double min_z = std::numeric_limits<double>::infinity();
  for (const auto& q : loaded.cloud->points) {
    if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) continue;
    pcl::PointXYZRGB p;
    p.x = q.x;
    p.y = q.y;
    p.z = q.z;
    p.r = p.g = p.b = 200;
    cloud->push_back(p);
    min_z = std::min(min_z, static_cast<double>(q.z));
  }
  if (cloud->empty()) return InvalidInput("real cloud " + spec.name + ": no finite points");
  cloud->width = static_cast<uint32_t>(cloud->size());
  cloud->height = 1;
  cloud->is_dense = true;
  Sample s;
  s.id = "real/" + spec.name;
  s.cloud = cloud;
  s.T_world_sensor = Pose::Identity();
  s.ground_z_m = min_z;
  return s;
}

// The bounding-box extents of a real cloud (to check the file's up axis), metres.
void SetExtents(const pcl::PointCloud<pcl::PointXYZRGB>& cloud, ResultRow* row) {
  const P03Rows& f = Rows();
  Eigen::Vector3f lo = cloud.points[0].getVector3fMap(), hi = lo;
  for (const auto& q : cloud.points) {
    lo = lo.cwiseMin(q.getVector3fMap());
    hi = hi.cwiseMax(q.getVector3fMap());
  }
  f.extent_x_m.Set(row, hi.x() - lo.x());
  f.extent_y_m.Set(row, hi.y() - lo.y());
  f.extent_z_m.Set(row, hi.z() - lo.z());
}

// One row per method with `status` ("predicted" empty): the trial's input could not be made.
std::vector<ResultRow> StatusRows(kit::TrialRows* rows, const std::vector<MethodSpec>& methods, const Status& status,
                                  reports::RowStatus kind) {
  for (const auto& m : methods) {
    ResultRow row = rows->Start(m.label);
    if (kind == reports::RowStatus::kSkipped) {
      kit::MarkSkipped(&row, status.message());
    } else {
      kit::MarkFailed(&row, status);
    }
    Rows().common.predicted.Set(&row, "");
    rows->Add(std::move(row));
  }
  return rows->Take();
}

std::map<std::string, int> CountLabels(const std::vector<LabeledSample>& samples) {
  std::map<std::string, int> n;
  for (const auto& s : samples) ++n[s.label];
  return n;
}

class P03LidarClassification final : public PlannedExperiment {
 public:
  P03LidarClassification(std::shared_ptr<const Registries> methods, const ExperimentSpec& spec, P03Params params)
      : spec_(spec),
        params_(std::move(params)),
        methods_(std::move(methods)),
        trained_(MethodLabels(params_.methods), MethodsFromSpecs(methods_->classifiers, params_.methods)) {
    PlanSegments();
    PlanTrials();
  }

  const std::vector<std::string>& TrialIds() const override { return ids_; }
  const kit::RowSchema* RowFields() const override { return &Rows().schema; }
  std::optional<std::vector<std::string>> MetricNames() const override { return P03MetricNames(params_); }

  std::vector<ResultRow> RunTrial(size_t index, WorkerContext& context) const override;

  Status Aggregate(const std::vector<ResultRow>& rows, reports::ExperimentReport* report) const override {
    P03ReportInput in{&params_, &folds_, &segment_labels_, {}};
    {
      std::lock_guard<std::mutex> lock(counts_mutex_);
      in.template_counts = template_counts_;
    }
    return AggregateP03Rows(rows, in, report);
  }

 private:
  struct Trial {
    size_t condition;
    size_t segment;
    int real;  // index into real_clouds, or -1
  };

  // Segment ids and folds are known without generating any data.
  void PlanSegments() {
    for (const auto& label : perceptbench::p03::UrbanClasses()) {
      auto it = params_.field.class_counts.find(label);
      for (int i = 0; it != params_.field.class_counts.end() && i < it->second; ++i) {
        char id[64];
        std::snprintf(id, sizeof(id), "%s_%03d", label.c_str(), i);
        segment_ids_.push_back(id);
        segment_labels_.push_back(label);
      }
    }
    folds_ = StratifiedFolds(segment_labels_, params_.folds, spec_.seed, "p03_folds", perceptbench::p03::UrbanClasses());
  }

  // Condition major, then fold, then segment; the real clouds last, classified by the first CAD
  // condition's templates (field-trained: by fold 0's training set).
  void PlanTrials() {
    const bool prefix = params_.conditions.size() > 1;
    for (size_t c = 0; c < params_.conditions.size(); ++c) {
      for (int f = 0; f < params_.folds; ++f) {
        for (size_t s : SplitFold(folds_, f).test) {
          std::string id = prefix ? "train=" + params_.conditions[c].name + "/" : "";
          id += "fold=" + std::to_string(f) + "/segment=" + segment_ids_[s];
          trials_.push_back({c, s, -1});
          ids_.push_back(id);
        }
      }
    }
    size_t cad_condition = params_.conditions.size();
    for (size_t c = 0; c < params_.conditions.size(); ++c) {
      if (params_.conditions[c].cad) cad_condition = std::min(cad_condition, c);
    }
    if (cad_condition == params_.conditions.size()) cad_condition = 0;
    for (size_t r = 0; r < params_.real_clouds.size(); ++r) {
      trials_.push_back({cad_condition, 0, static_cast<int>(r)});
      ids_.push_back("real=" + params_.real_clouds[r].name);
    }
  }

  // The field segments, generated once (the first trial that needs them; the others wait).
  Result<const std::vector<Segment>*> FieldSegments() const {
    std::lock_guard<std::mutex> lock(data_mutex_);
    if (!field_done_) {
      field_done_ = true;
      auto made = perceptbench::p03::MakeFieldSegments(params_.field, spec_.seed);
      if (!made.ok()) {
        field_status_ = made.status().WithContext("field segments");
      } else {
        field_ = std::move(made).value();
      }
    }
    if (!field_status_.ok()) return field_status_;
    return &field_;
  }

  // The training samples of (condition, test fold): the CAD templates, or the field segments of every
  // other fold.
  Result<std::vector<LabeledSample>> TrainingSamples(const Condition& c, int fold) const {
    std::vector<LabeledSample> training;
    if (c.cad) {
      auto params = params_.cad;
      params.gap = c.gap;
      auto templates = perceptbench::p03::MakeCadTemplates(params, spec_.seed);
      if (!templates.ok()) return templates.status().WithContext("CAD templates");
      for (const auto& t : *templates) training.push_back({perceptbench::p03::ToSample(t, 0), t.label});
      std::lock_guard<std::mutex> lock(counts_mutex_);
      template_counts_[c.name] = CountLabels(training);
      return training;
    }
    PB_ASSIGN_OR_RETURN(const std::vector<Segment>* field, FieldSegments());
    for (size_t s : SplitFold(folds_, fold).train) {
      training.push_back({perceptbench::p03::ToSample((*field)[s], 0), (*field)[s].label});
    }
    return training;
  }

  // The trained classifiers of (condition, test fold); fold -1 = real clouds (CAD: the templates;
  // field: the segments of every fold but 0).
  Result<const ClassifierSet*> Trained(size_t condition, int fold, const StopToken& stop) const {
    const Condition& c = params_.conditions[condition];
    const int test_fold = std::max(fold, 0);
    const std::string key = c.cad ? c.name : c.name + "/" + std::to_string(test_fold);
    return trained_.Get(
        key, [&] { return TrainingSamples(c, test_fold); }, " (" + key + ")", stop);
  }

  ExperimentSpec spec_;
  P03Params params_;
  std::shared_ptr<const Registries> methods_;  // the run's method registries
  std::vector<std::string> segment_ids_, segment_labels_;
  std::vector<int> folds_;
  std::vector<Trial> trials_;
  std::vector<std::string> ids_;
  TrainedClassifierSets trained_;

  mutable std::mutex data_mutex_;
  mutable bool field_done_ = false;
  mutable Status field_status_;
  mutable std::vector<Segment> field_;
  mutable std::mutex counts_mutex_;
  mutable std::map<std::string, std::map<std::string, int>> template_counts_;
};

std::vector<ResultRow> P03LidarClassification::RunTrial(size_t index, WorkerContext& context) const {
  const P03Rows& f = Rows();
  const Trial& trial = trials_[index];
  const bool real = trial.real >= 0;
  const std::string truth = real ? params_.real_clouds[trial.real].label : segment_labels_[trial.segment];
  const int fold = real ? 0 : folds_[trial.segment];
  kit::TrialRows rows(ids_[index], {{f.common.truth.key(), truth},
                                    {f.fold.key(), std::to_string(fold)},
                                    {f.train.key(), params_.conditions[trial.condition].name},
                                    {f.segment.key(), real ? params_.real_clouds[trial.real].name
                                                           : segment_ids_[trial.segment]}});
  Sample sample;
  std::optional<double> distance_m;
  if (real) {
    auto loaded = LoadRealSample(params_.real_clouds[trial.real]);
    if (!loaded.ok()) {
      const bool absent = loaded.status().code() == StatusCode::kNotFound;
      return StatusRows(&rows, params_.methods, loaded.status(),
                        absent ? reports::RowStatus::kSkipped : reports::RowStatus::kFailed);
    }
    sample = std::move(loaded).value();
  } else {
    auto field = FieldSegments();
    if (!field.ok()) return StatusRows(&rows, params_.methods, field.status(), reports::RowStatus::kFailed);
    sample = perceptbench::p03::ToSample((**field)[trial.segment], 0);
    distance_m = (**field)[trial.segment].distance_m;
  }
  sample.seed = StreamSeed(spec_.seed, ids_[index], "method");
  auto trained = Trained(trial.condition, real ? -1 : fold, context.stop());
  if (!trained.ok()) return StatusRows(&rows, params_.methods, trained.status(), reports::RowStatus::kFailed);

  for (size_t m = 0; m < params_.methods.size(); ++m) {
    ResultRow row = rows.Start(params_.methods[m].label);
    const TimedClassification c = ClassifyTimed(*(**trained)[m], sample);
    f.common.points.Set(&row, sample.cloud ? sample.cloud->size() : 0);
    if (distance_m) f.distance_m.Set(&row, *distance_m);
    if (real && sample.cloud && !sample.cloud->empty()) SetExtents(*sample.cloud, &row);
    if (kit::RecordOutcome(f.common, c, truth, &row) && !c.result.ranking.empty()) {
      f.nearest.Set(&row, c.result.ranking.front().nearest_id);
    }
    rows.Add(std::move(row));
  }
  return rows.Take();
}

}  // namespace
}  // namespace p03

Result<std::unique_ptr<PlannedExperiment>> PlanP03LidarClassification(const ExperimentSpec& spec,
                                                                      const FamilyContext& context) {
  p03::P03Params params;
  PB_RETURN_IF_ERROR(p03::ReadP03Params(spec, *context.methods, &params));
  return std::unique_ptr<PlannedExperiment>(
      new p03::P03LidarClassification(context.methods, spec, std::move(params)));
}

}  // namespace perceptbench::experiments
