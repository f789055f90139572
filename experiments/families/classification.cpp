#include "experiments/families/classification.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cstdio>
#include <iterator>
#include <optional>
#include <string>
#include <utility>

#include "datasets/core/rng.h"
#include "datasets/procedural/cad_library.h"
#include "experiments/evaluators/classification_metrics.h"
#include "experiments/evaluators/timing_stats.h"
#include "experiments/families/kit/trained_classifiers.h"
#include "experiments/families/method_specs.h"
#include "experiments/families/spec_readers.h"
#include "methods/register_builtin.h"
#include "renderers/sensors/kinect_model.h"
#include "renderers/views/organized_cloud.h"
#include "renderers/views/view_sampling.h"
#include "reports/text_format.h"

namespace perceptbench::experiments {
namespace {

using reports::FormatFixedC;
using reports::ResultRow;


// Sensor noise on the test views (experiment file: noise.model).
enum class TestNoise { kNone, kKinect, kGaussian };
// Each value's name in experiment files, in the order error messages list them.
constexpr std::pair<TestNoise, const char*> kTestNoiseNames[] = {
    {TestNoise::kNone, "none"}, {TestNoise::kKinect, "kinect"}, {TestNoise::kGaussian, "gaussian"}};

std::optional<TestNoise> ParseTestNoise(const std::string& name) {
  for (const auto& [value, text] : kTestNoiseNames) {
    if (name == text) return value;
  }
  return std::nullopt;
}

// "none, kinect or gaussian".
std::string TestNoiseChoices() {
  std::string out;
  const size_t n = std::size(kTestNoiseNames);
  for (size_t i = 0; i < n; ++i) out += (i == 0 ? "" : i + 1 == n ? " or " : ", ") + std::string(kTestNoiseNames[i].second);
  return out;
}

struct ClassificationParams {
  std::vector<std::string> categories;
  int instances_per_category = 3;  // variants 0..n-1 per category
  int train_instances = 1;         // variants [0, train_instances) train, the rest test
  // protocol.folds (k-fold over instances, protocols/protocol.h): instance v of every category is in
  // fold v % folds; fold `fold` is held out, the others train. folds = 0: train_instances split.
  int folds = 0, fold = -1;
  ViewSamplingParams train_views;  // default: icosahedron vertices level 1 (42 views, paper p01)
  ViewSamplingParams test_views;   // default: icosahedron vertices level 0 (12 views)
  int width = 160, height = 120;   // pixels (Kinect v1 field of view at a quarter of the size)
  TestNoise noise = TestNoise::kNone;  // applied to test views only
  double gaussian_sigma_mm = 1.0;  // gaussian mode: isotropic depth noise sigma, mm
  std::vector<MethodSpec> methods;
};

Status ReadParams(const ExperimentSpec& spec, const Registries& registries, ClassificationParams* p) {
  const ConfigNode& root = spec.root;
  PB_ASSIGN_OR_RETURN(ConfigNode dataset, root.Child("dataset"));
  std::string kind = "procedural";
  PB_RETURN_IF_ERROR(dataset.Read("kind", &kind));
  if (kind != "procedural") return dataset.Child("kind").value().Error("classification supports dataset kind 'procedural' only");
  PB_ASSIGN_OR_RETURN(ConfigNode categories, dataset.Child("categories"));
  PB_ASSIGN_OR_RETURN(p->categories, ReadCategories(categories));
  if (p->categories.size() < 2) return categories.Error("need at least two categories to classify");
  PB_RETURN_IF_ERROR(dataset.Read("instances_per_category", &p->instances_per_category, 2, 1000));
  PB_RETURN_IF_ERROR(dataset.Read("train_instances", &p->train_instances, 1, 999));
  if (p->train_instances >= p->instances_per_category) {
    return dataset.Child("train_instances").value().Error("must be smaller than instances_per_category (some instances must be held out)");
  }
  if (auto protocol = root.OptionalChild("protocol")) {
    PB_RETURN_IF_ERROR(protocol->Read("folds", &p->folds, 2, 1000));
    PB_RETURN_IF_ERROR(protocol->Read("fold", &p->fold, 0, 999));
    if (p->folds > 0) {
      if (dataset.Has("train_instances")) {
        return dataset.Child("train_instances").value().Error("not used with protocol.folds (each fold of instances is held out in turn)");
      }
      if (p->instances_per_category < p->folds) {
        return dataset.Child("instances_per_category").value().Error("must be at least protocol.folds (every fold needs an instance)");
      }
    }
  }
  p->train_views.subdivision_level = 1;
  p->test_views.subdivision_level = 0;
  if (auto v = root.OptionalChild("train_views")) PB_RETURN_IF_ERROR(ReadViewSampling(*v, &p->train_views));
  if (auto v = root.OptionalChild("test_views")) PB_RETURN_IF_ERROR(ReadViewSampling(*v, &p->test_views));
  if (auto camera = root.OptionalChild("camera")) PB_RETURN_IF_ERROR(ReadCameraSize(*camera, &p->width, &p->height));
  if (auto noise = root.OptionalChild("noise")) {
    std::string model = "none";
    PB_RETURN_IF_ERROR(noise->Read("model", &model));
    const std::optional<TestNoise> parsed = ParseTestNoise(model);
    if (!parsed) return noise->Child("model").value().Error("expected " + TestNoiseChoices() + ", got '" + model + "'");
    p->noise = *parsed;
    PB_RETURN_IF_ERROR(noise->Read("sigma_mm", &p->gaussian_sigma_mm, 0.0, 100.0));
  }
  PB_ASSIGN_OR_RETURN(ConfigNode methods, root.Child("methods"));
  PB_ASSIGN_OR_RETURN(p->methods, ReadMethodSpecs(methods, [&](const ConfigNode& item, MethodSpec* m) {
                        return CheckCreatable(registries.classifiers, *m, item);
                      }));
  return Status::Ok();
}

// Whether instance `variant` of a category trains (else it is held out and tested).
bool IsTrainingInstance(const ClassificationParams& p, int variant) {
  if (p.folds > 0) return variant % p.folds != p.fold;
  return variant < p.train_instances;
}

class Classification final : public PlannedExperiment {
 public:
  Classification(std::shared_ptr<const Registries> methods, const ExperimentSpec& spec, ClassificationParams params)
      : spec_(spec),
        params_(std::move(params)),
        methods_(std::move(methods)),
        trained_(MethodLabels(params_.methods), [this](size_t m) {
          return methods_->classifiers.Create(params_.methods[m].name, params_.methods[m].params);
        }) {
    test_poses_ = SampleViews(params_.test_views).value();
    for (const auto& category : params_.categories) {
      for (int v = 0; v < params_.instances_per_category; ++v) {
        if (IsTrainingInstance(params_, v)) continue;
        for (size_t k = 0; k < test_poses_.size(); ++k) {
          tests_.push_back({category, v, k});
          char id[160];
          std::snprintf(id, sizeof(id), "model=%s/view=%03zu", procedural::CadModelId(category, v).c_str(), k);
          ids_.push_back(id);
        }
      }
    }
  }

  const std::vector<std::string>& TrialIds() const override { return ids_; }

  std::vector<ResultRow> RunTrial(size_t index, WorkerContext& context) const override {
    const TestCase& test = tests_[index];
    auto failed_rows = [&](const Status& s) {
      std::vector<ResultRow> rows;
      for (const auto& m : params_.methods) {
        ResultRow row;
        row.trial_id = ids_[index];
        row.method = m.label;
        row.status = reports::RowStatus::kFailed;
        row.message = s.message();
        row.labels["truth"] = test.category;
        rows.push_back(row);
      }
      return rows;
    };
    auto trained = Trained(context);
    if (!trained.ok()) return failed_rows(trained.status());
    auto model = procedural::MakeCadModel(test.category, test.variant, spec_.seed);
    if (!model.ok()) return failed_rows(model.status());
    auto view = RenderView(context, *model, test_poses_[test.view]);
    if (!view.ok()) return failed_rows(view.status());
    if (params_.noise != TestNoise::kNone) {
      KinectNoiseParams noise;
      if (params_.noise == TestNoise::kGaussian) {
        noise.mode = KinectNoiseParams::Mode::kIsotropicGaussian;
        noise.gaussian_sigma_mm = params_.gaussian_sigma_mm;
      }
      auto noisy = ApplyKinectNoise(*view, noise, StreamSeed(spec_.seed, ids_[index], "sensor_noise"));
      if (!noisy.ok()) return failed_rows(noisy.status());
      view = std::move(noisy);
    }
    Sample sample = ToSample(*view, ids_[index]);
    sample.seed = StreamSeed(spec_.seed, ids_[index], "method");

    std::vector<ResultRow> rows;
    for (size_t m = 0; m < params_.methods.size(); ++m) {
      ResultRow row;
      row.trial_id = ids_[index];
      row.method = params_.methods[m].label;
      row.labels["truth"] = test.category;
      row.labels["model"] = model->id;
      const TimedClassification c = ClassifyTimed(*(**trained)[m], sample);
      row.timings_ms["classify"] = c.classify_ms;
      for (const auto& stage : c.result.times.stages) row.timings_ms["stage." + stage.stage] = stage.ms;
      if (!c.ok()) {
        row.status = reports::RowStatus::kFailed;
        row.message = c.result.status.message();
        row.labels["predicted"] = "";
        rows.push_back(row);
        continue;
      }
      row.labels["predicted"] = c.result.TopLabel();
      row.values["correct"] = c.Correct(test.category) ? 1.0 : 0.0;
      row.values["truth_rank"] = c.TruthRank(test.category);  // 1 = top; -1 = not ranked
      row.values["points"] = sample.cloud->size();
      rows.push_back(row);
    }
    return rows;
  }

  Status Aggregate(const std::vector<ResultRow>& rows, reports::ExperimentReport* report) const override {
    using reports::Direction;
    for (const auto& method : params_.methods) {
      std::vector<std::string> truth, predicted;
      std::vector<double> classify_ms;
      int top2 = 0;
      for (const auto& r : rows) {
        if (r.method != method.label) continue;
        truth.push_back(r.labels.at("truth"));
        predicted.push_back(r.status == reports::RowStatus::kOk ? r.labels.at("predicted") : "");
        if (r.status == reports::RowStatus::kOk) {
          const double rank = r.values.at("truth_rank");
          top2 += rank >= 1 && rank <= 2;
          classify_ms.push_back(r.timings_ms.at("classify"));
        }
      }
      if (truth.empty()) continue;
      PB_ASSIGN_OR_RETURN(auto cm, evaluators::MakeConfusionMatrix(params_.categories, truth, predicted));
      const auto cr = evaluators::MakeClassificationReport(cm);
      auto metric = [&](const std::string& name, double value, Direction d, bool timing = false) {
        reports::Metric m;
        m.name = name + "/" + method.label;
        m.value = value;
        m.direction = d;
        m.is_timing = timing;
        if (timing) m.repeats = classify_ms;
        report->metrics.push_back(m);
      };
      metric("accuracy", cr.accuracy, Direction::kHigherIsBetter);
      metric("top2_accuracy", double(top2) / truth.size(), Direction::kHigherIsBetter);
      metric("macro_f1", cr.macro.f1, Direction::kHigherIsBetter);
      if (!classify_ms.empty()) metric("classify_ms", evaluators::Median(classify_ms), Direction::kLowerIsBetter, true);

      // Per-stage time of the method (median over test samples, p90 whisker), as the method reports it.
      std::map<std::string, std::vector<double>> stage_ms;
      for (const auto& r : rows) {
        if (r.method != method.label || r.status != reports::RowStatus::kOk) continue;
        for (const auto& [stage, ms] : r.timings_ms) stage_ms[stage].push_back(ms);
      }
      reports::BarChartFigure bars;
      bars.id = "stage_ms_" + method.label;
      bars.title = "Time per test sample, " + method.label + " (median, p90 whisker)";
      bars.value_label = "ms";
      for (const auto& [stage, values] : stage_ms) {
        bars.labels.push_back(stage);
        bars.values.push_back(evaluators::Median(values));
        bars.upper.push_back(evaluators::P90(values));
      }
      if (!bars.labels.empty()) report->bar_charts.push_back(std::move(bars));

      reports::ConfusionMatrixFigure fig;
      fig.id = "confusion_" + method.label;
      fig.title = "Confusion matrix, " + method.label + " (rows: truth, columns: predicted; last column: failed/rejected)";
      fig.labels = params_.categories;
      fig.labels.push_back("(none)");
      for (const auto& row : cm.counts) {
        fig.counts.emplace_back(row.begin(), row.end());
      }
      fig.counts.emplace_back(fig.labels.size(), 0.0);  // no true "(none)" class: keep the matrix square
      report->confusion_matrices.push_back(std::move(fig));

      reports::Table table{"per_class_" + method.label, "Per-class precision, recall and F1, " + method.label,
                           {"class", "precision", "recall", "f1", "support"}, {}};
      for (const auto& c : cr.per_class) {
        table.rows.push_back({c.label, FormatFixedC(c.precision, 4), FormatFixedC(c.recall, 4), FormatFixedC(c.f1, 4), std::to_string(c.support)});
      }
      report->tables.push_back(std::move(table));
    }
    return Status::Ok();
  }

 private:
  struct TestCase {
    std::string category;
    int variant;
    size_t view;
  };

  Result<RenderedView> RenderView(WorkerContext& context, const CadModel& model, const Pose& T_obj_cam) const {
    RenderOptions options;
    options.normals = params_.noise == TestNoise::kKinect;  // the Kinect model needs incidence angles
    options.mask = false;
    return context.RenderCached(model.id, *model.mesh, CameraIntrinsics::KinectV1(params_.width, params_.height),
                                T_obj_cam, options);
  }

  static Sample ToSample(const RenderedView& view, const std::string& id) {
    auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZRGB>>();
    ToOrganizedCloud(view, cloud.get());
    Sample s;
    s.id = id;
    s.cloud = cloud;
    s.rgb = view.rgb;
    s.depth = view.depth;
    s.intrinsics = view.intrinsics;
    return s;
  }

  // Every method trained once, on the first worker that needs it (it renders with that worker's
  // context); the others wait. Deterministic: training depends only on the spec.
  Result<const ClassifierSet*> Trained(WorkerContext& context) const {
    return trained_.Get("all", [&] { return TrainingSamples(context); });
  }

  Result<std::vector<LabeledSample>> TrainingSamples(WorkerContext& context) const {
    std::vector<LabeledSample> training;
    auto poses = SampleViews(params_.train_views);
    if (!poses.ok()) return poses.status();
    for (const auto& category : params_.categories) {
      for (int v = 0; v < params_.instances_per_category; ++v) {
        if (!IsTrainingInstance(params_, v)) continue;
        auto model = procedural::MakeCadModel(category, v, spec_.seed);
        if (!model.ok()) return model.status();
        for (size_t k = 0; k < poses->size(); ++k) {
          auto view = RenderView(context, *model, (*poses)[k]);
          if (!view.ok()) return view.status();
          char id[160];
          std::snprintf(id, sizeof(id), "%s/view_%03zu", model->id.c_str(), k);
          training.push_back({ToSample(*view, id), category});
        }
      }
    }
    return training;
  }

  ExperimentSpec spec_;
  ClassificationParams params_;
  std::shared_ptr<const Registries> methods_;  // the run's method registries
  std::vector<Pose> test_poses_;
  std::vector<TestCase> tests_;
  std::vector<std::string> ids_;
  TrainedClassifierSets trained_;
};

}  // namespace

Result<std::unique_ptr<PlannedExperiment>> PlanClassification(const ExperimentSpec& spec,
                                                              const FamilyContext& context) {
  const Registries& registries = *context.methods;
  ClassificationParams params;
  PB_RETURN_IF_ERROR(ReadParams(spec, registries, &params));
  return std::unique_ptr<PlannedExperiment>(new Classification(context.methods, spec, std::move(params)));
}

}  // namespace perceptbench::experiments
