#include "experiments/families/classification.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cstdio>
#include <iterator>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "datasets/core/rng.h"
#include "datasets/mesh_folder/mesh_folder.h"
#include "datasets/procedural/cad_library.h"
#include "experiments/evaluators/classification_metrics.h"
#include "experiments/evaluators/timing_stats.h"
#include "experiments/families/kit/classification_summary.h"
#include "experiments/families/kit/classified_fields.h"
#include "experiments/families/kit/mesh_folder_dataset.h"
#include "experiments/families/kit/metric_sink.h"
#include "experiments/families/kit/row_index.h"
#include "experiments/families/kit/row_schema.h"
#include "experiments/families/kit/trained_classifiers.h"
#include "experiments/families/kit/trial_rows.h"
#include "experiments/families/method_specs.h"
#include "experiments/families/spec_readers.h"
#include "methods/register_builtin.h"
#include "renderers/sensors/kinect_model.h"
#include "renderers/views/organized_cloud.h"
#include "renderers/views/view_sampling.h"

namespace perceptbench::experiments {
namespace {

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

// "a, b <last> c" for items {a, b, c}.
std::string Enumerate(const std::vector<std::string>& items, const std::string& last) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) {
    out += (i == 0 ? "" : i + 1 == items.size() ? " " + last + " " : ", ") + items[i];
  }
  return out;
}

// "none, kinect or gaussian".
std::string TestNoiseChoices() {
  std::vector<std::string> names;
  for (const auto& entry : kTestNoiseNames) names.push_back(entry.second);
  return Enumerate(names, "or");
}

struct ClassificationParams {
  std::vector<std::string> categories;
  int instances_per_category = 3;  // procedural: variants 0..n-1 per category
  // dataset kind mesh_folder: the user's models; instance v of category c is folder->models[by_category[c][v]]
  // (models of a category in id order). Null for kind procedural.
  std::shared_ptr<const MeshFolder> folder;
  std::vector<std::vector<size_t>> by_category;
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

// Kind procedural: categories of the procedural CAD library, instances_per_category seeded variants each.
Status ReadProceduralDataset(const ConfigNode& dataset, ClassificationParams* p) {
  PB_ASSIGN_OR_RETURN(ConfigNode categories, dataset.Child("categories"));
  PB_ASSIGN_OR_RETURN(p->categories, ReadCategories(categories));
  if (p->categories.size() < 2) return categories.Error("need at least two categories to classify");
  PB_RETURN_IF_ERROR(dataset.Read("instances_per_category", &p->instances_per_category, 2, 1000));
  return Status::Ok();
}

// Kind mesh_folder: the user's meshes (kit/mesh_folder_dataset.h); categories from the sidecar's labels,
// instances = the models of a category.
Status ReadMeshFolderDataset(const ConfigNode& dataset, ClassificationParams* p) {
  PB_ASSIGN_OR_RETURN(p->folder, kit::ReadMeshFolderDataset(dataset));
  kit::MeshFolderCategories grouped = kit::GroupByCategory(*p->folder);
  if (grouped.categories.size() < 2) {
    return dataset.Child("path").value().Error(p->folder->path + ": need at least two categories to classify, found " +
                                               std::to_string(grouped.categories.size()) +
                                               " (set each model's category in models.yaml)");
  }
  p->instances_per_category = 1000;
  for (const auto& models : grouped.models) p->instances_per_category = std::min(p->instances_per_category, int(models.size()));
  p->categories = std::move(grouped.categories);
  p->by_category = std::move(grouped.models);
  return Status::Ok();
}

// Each dataset kind's name in experiment files (dataset.kind) and its reader.
struct DatasetKind {
  const char* name;
  Status (*read)(const ConfigNode& dataset, ClassificationParams* p);
};
constexpr DatasetKind kDatasetKinds[] = {{"procedural", ReadProceduralDataset},
                                         {"mesh_folder", ReadMeshFolderDataset}};

// "category 'box' has 1 model(s) (box_a)" for the smallest category of a mesh folder.
std::string SmallestCategory(const ClassificationParams& p) {
  size_t c = 0;
  for (size_t k = 0; k < p.by_category.size(); ++k) c = p.by_category[k].size() < p.by_category[c].size() ? k : c;
  std::string ids;
  for (size_t i : p.by_category[c]) ids += (ids.empty() ? "" : ", ") + p.folder->models[i].model.id;
  return "category '" + p.categories[c] + "' has " + std::to_string(p.by_category[c].size()) + " model(s) (" + ids + ")";
}

Status ReadDataset(const ConfigNode& root, ClassificationParams* p) {
  PB_ASSIGN_OR_RETURN(ConfigNode dataset, root.Child("dataset"));
  std::string kind = "procedural";
  PB_RETURN_IF_ERROR(dataset.Read("kind", &kind));
  const auto reader = std::find_if(std::begin(kDatasetKinds), std::end(kDatasetKinds),
                                   [&](const DatasetKind& k) { return kind == k.name; });
  if (reader == std::end(kDatasetKinds)) {
    std::vector<std::string> kinds;
    for (const DatasetKind& k : kDatasetKinds) kinds.push_back("'" + std::string(k.name) + "'");
    return dataset.Child("kind").value().Error("classification supports dataset kinds " + Enumerate(kinds, "and") +
                                               ", got '" + kind + "'");
  }
  PB_RETURN_IF_ERROR(reader->read(dataset, p));
  const std::string smallest = p->folder ? ": " + SmallestCategory(*p) : "";
  PB_RETURN_IF_ERROR(dataset.Read("train_instances", &p->train_instances, 1, 999));
  if (p->train_instances >= p->instances_per_category) {
    const std::string what = p->folder ? "every category needs more models than train_instances" : "must be smaller than instances_per_category";
    return (dataset.Has("train_instances") ? dataset.Child("train_instances").value() : dataset)
        .Error(what + " (some instances must be held out)" + smallest);
  }
  if (auto protocol = root.OptionalChild("protocol")) {
    PB_RETURN_IF_ERROR(protocol->Read("folds", &p->folds, 2, 1000));
    PB_RETURN_IF_ERROR(protocol->Read("fold", &p->fold, 0, 999));
    if (p->folds > 0) {
      if (dataset.Has("train_instances")) {
        return dataset.Child("train_instances").value().Error("not used with protocol.folds (each fold of instances is held out in turn)");
      }
      if (p->instances_per_category < p->folds) {
        if (p->folder) return protocol->Child("folds").value().Error("every category needs at least protocol.folds models" + smallest);
        return dataset.Child("instances_per_category").value().Error("must be at least protocol.folds (every fold needs an instance)");
      }
    }
  }
  return Status::Ok();
}

Status ReadParams(const ExperimentSpec& spec, const Registries& registries, ClassificationParams* p) {
  const ConfigNode& root = spec.root;
  PB_RETURN_IF_ERROR(ReadDataset(root, p));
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

// Instances of category `c`: its models (mesh_folder) or instances_per_category variants (procedural).
int InstanceCount(const ClassificationParams& p, size_t c) {
  return p.folder ? int(p.by_category[c].size()) : p.instances_per_category;
}

// Instance `variant` of category `c`.
Result<CadModel> InstanceModel(const ClassificationParams& p, size_t c, int variant, uint64_t seed) {
  if (p.folder) return p.folder->models[p.by_category[c][variant]].model;
  return procedural::MakeCadModel(p.categories[c], variant, seed);
}

// Every column of the family's rows.
struct ClassificationRows {
  kit::RowSchema schema;
  kit::ClassifiedFields common{&schema,
                               {"the test object's category", "the method's top label; empty when it failed",
                                "points in the test cloud (NaN depth pixels included)", /*classify=*/true,
                                /*empty_predicted_on_failure=*/true}};
  kit::LabelField model = schema.Label("model", "the test object's CAD model id");
  kit::ValueField truth_rank = schema.Value("truth_rank", "", "rank of the true category in the method's ranking (1 = top; -1 = not ranked)");
};

const ClassificationRows& Rows() {
  static const ClassificationRows kRows;
  return kRows;
}

class Classification final : public PlannedExperiment {
 public:
  Classification(std::shared_ptr<const Registries> methods, const ExperimentSpec& spec, ClassificationParams params)
      : spec_(spec),
        params_(std::move(params)),
        methods_(std::move(methods)),
        trained_(MethodLabels(params_.methods), MethodsFromSpecs(methods_->classifiers, params_.methods)) {
    test_poses_ = SampleViews(params_.test_views).value();
    for (size_t c = 0; c < params_.categories.size(); ++c) {
      const std::string& category = params_.categories[c];
      for (int v = 0; v < InstanceCount(params_, c); ++v) {
        if (IsTrainingInstance(params_, v)) continue;
        const std::string model_id = params_.folder ? params_.folder->models[params_.by_category[c][v]].model.id
                                                    : procedural::CadModelId(category, v);
        for (size_t k = 0; k < test_poses_.size(); ++k) {
          tests_.push_back({category, c, v, k});
          char id[160];
          std::snprintf(id, sizeof(id), "model=%s/view=%03zu", model_id.c_str(), k);
          ids_.push_back(id);
        }
      }
    }
  }

  const std::vector<std::string>& TrialIds() const override { return ids_; }

  const kit::RowSchema* RowFields() const override { return &Rows().schema; }
  std::optional<std::vector<std::string>> MetricNames() const override {
    std::vector<std::string> names;
    for (const auto& m : params_.methods) {
      for (const char* metric : {"accuracy", "top2_accuracy", "macro_f1", "classify_ms"}) {
        names.push_back(std::string(metric) + "/" + m.label);
      }
    }
    return names;
  }

  std::vector<ResultRow> RunTrial(size_t index, WorkerContext& context) const override {
    const ClassificationRows& f = Rows();
    const TestCase& test = tests_[index];
    kit::TrialRows rows(ids_[index], {{f.common.truth.key(), test.category}});
    const std::vector<std::string> labels = MethodLabels(params_.methods);
    auto trained = Trained(context);
    if (!trained.ok()) return rows.FailAll(labels, trained.status());
    auto model = InstanceModel(params_, test.category_index, test.variant, spec_.seed);
    if (!model.ok()) return rows.FailAll(labels, model.status());
    auto sample = TestSample(context, *model, index);
    if (!sample.ok()) return rows.FailAll(labels, sample.status());

    for (size_t m = 0; m < params_.methods.size(); ++m) {
      ResultRow row = rows.Start(labels[m]);
      f.model.Set(&row, model->id);
      const TimedClassification c = ClassifyTimed(*(**trained)[m], *sample);
      if (kit::RecordOutcome(f.common, c, test.category, &row)) {
        f.truth_rank.Set(&row, c.TruthRank(test.category));
        f.common.points.Set(&row, sample->cloud->size());
      }
      rows.Add(std::move(row));
    }
    return rows.Take();
  }

  Status Aggregate(const std::vector<ResultRow>& rows, reports::ExperimentReport* report) const override {
    const ClassificationRows& f = Rows();
    const kit::RowIndex index(rows);
    kit::MetricSink sink(report);
    for (const auto& method : params_.methods) {
      const kit::ScoredLabels scored = kit::CollectScored(rows, method.label, f.common.truth, f.common.predicted);
      if (scored.truth.empty()) continue;
      const kit::RowRefs& ok = index.Ok(method.label);
      int top2 = 0;
      for (const ResultRow* r : ok) {
        const double rank = f.truth_rank.Get(*r).value_or(-1);
        top2 += rank >= 1 && rank <= 2;
      }
      PB_ASSIGN_OR_RETURN(auto cm, evaluators::MakeConfusionMatrix(params_.categories, scored.truth, scored.predicted));
      const auto cr = evaluators::MakeClassificationReport(cm);
      sink.Add("accuracy/" + method.label, cr.accuracy, reports::Direction::kHigherIsBetter);
      sink.Add("top2_accuracy/" + method.label, double(top2) / scored.truth.size(), reports::Direction::kHigherIsBetter);
      sink.Add("macro_f1/" + method.label, cr.macro.f1, reports::Direction::kHigherIsBetter);
      const std::vector<double> classify_ms = kit::Collect(ok, *f.common.classify);
      if (!classify_ms.empty()) sink.AddMedianTiming("classify_ms/" + method.label, classify_ms);

      reports::BarChartFigure bars = kit::StageTimesChart(
          "stage_ms_" + method.label, "Time per test sample, " + method.label + " (median, p90 whisker)", ok);
      if (!bars.labels.empty()) report->bar_charts.push_back(std::move(bars));
      report->confusion_matrices.push_back(kit::ConfusionFigure(
          "confusion_" + method.label,
          "Confusion matrix, " + method.label + " (rows: truth, columns: predicted; last column: failed/rejected)", cm));
      report->tables.push_back(kit::PerClassTable("per_class_" + method.label,
                                                  "Per-class precision, recall and F1, " + method.label, cr));
    }
    if (params_.folder) kit::AddMeshFolderReport(*params_.folder, report);
    return Status::Ok();
  }

 private:
  struct TestCase {
    std::string category;
    size_t category_index;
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

  // The test view of trial `index`: rendered, with the experiment's test noise, as a Sample.
  Result<Sample> TestSample(WorkerContext& context, const CadModel& model, size_t index) const {
    PB_ASSIGN_OR_RETURN(RenderedView view, RenderView(context, model, test_poses_[tests_[index].view]));
    if (params_.noise != TestNoise::kNone) {
      KinectNoiseParams noise;
      if (params_.noise == TestNoise::kGaussian) {
        noise.mode = KinectNoiseParams::Mode::kIsotropicGaussian;
        noise.gaussian_sigma_mm = params_.gaussian_sigma_mm;
      }
      PB_ASSIGN_OR_RETURN(view, ApplyKinectNoise(view, noise, StreamSeed(spec_.seed, ids_[index], "sensor_noise")));
    }
    Sample sample = ToSample(view, ids_[index]);
    sample.seed = StreamSeed(spec_.seed, ids_[index], "method");
    return sample;
  }

  // `organized`: the test views keep the pixel grid; the training views keep only the points with a
  // return (ToFiniteCloud; every classifier drops the rest first), which bounds a 640x480 training
  // set's memory by its object points instead of 9.8 MB a view.
  static Sample ToSample(const RenderedView& view, const std::string& id, bool organized = true) {
    auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZRGB>>();
    if (organized) {
      ToOrganizedCloud(view, cloud.get());
    } else {
      ToFiniteCloud(view, cloud.get());
    }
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
    return trained_.Get("all", [&] { return TrainingSamples(context); }, "", context.stop());
  }

  Result<std::vector<LabeledSample>> TrainingSamples(WorkerContext& context) const {
    std::vector<LabeledSample> training;
    auto poses = SampleViews(params_.train_views);
    if (!poses.ok()) return poses.status();
    for (size_t c = 0; c < params_.categories.size(); ++c) {
      const std::string& category = params_.categories[c];
      for (int v = 0; v < InstanceCount(params_, c); ++v) {
        if (!IsTrainingInstance(params_, v)) continue;
        auto model = InstanceModel(params_, c, v, spec_.seed);
        if (!model.ok()) return model.status();
        for (size_t k = 0; k < poses->size(); ++k) {
          PB_RETURN_IF_ERROR(context.stop().Check("rendering the training views"));
          auto view = RenderView(context, *model, (*poses)[k]);
          if (!view.ok()) return view.status();
          char id[160];
          std::snprintf(id, sizeof(id), "%s/view_%03zu", model->id.c_str(), k);
          training.push_back({ToSample(*view, id, /*organized=*/false), category});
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
