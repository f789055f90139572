// Family p15_synthetic_noise (paper p15 Sec. VI-B, Fig. 4). See p15_families.h and p15_synthetic.h.
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "datasets/core/rng.h"
#include "experiments/families/kit/metric_sink.h"
#include "experiments/families/kit/row_index.h"
#include "experiments/families/kit/trial_rows.h"
#include "experiments/families/p15_vosch/p15_common.h"
#include "experiments/families/p15_vosch/p15_descriptor_cache.h"
#include "experiments/families/p15_vosch/p15_families.h"
#include "experiments/families/p15_vosch/p15_rows.h"
#include "experiments/families/p15_vosch/p15_synthetic.h"
#include "renderers/sensors/kinect_model.h"
#include "reports/text_format.h"

namespace perceptbench::experiments {
namespace {

using reports::FormatGeneralC;
using reports::ResultRow;
using Cloud = pcl::PointCloud<pcl::PointXYZRGB>;

// Every column of the family's rows.
struct SyntheticRows {
  SyntheticRows()
      : common(&schema, p15::ClassifiedOptions(/*classify=*/true)),
        entry(&schema),
        shape(schema.Label("shape", "the object's shape (paper Fig. 2)")),
        rotation(schema.Label("rotation", "none | random: the test cloud randomly rotated (Fig. 4)")),
        sigma_mm(schema.Value("sigma_mm", "mm", "Gaussian noise sigma added to the test cloud")) {}
  kit::RowSchema schema;
  kit::ClassifiedFields common;
  p15::EntryFields entry;
  kit::LabelField shape, rotation;
  kit::ValueField sigma_mm;
};

const SyntheticRows& Rows() {
  static const SyntheticRows kRows;
  return kRows;
}

struct SyntheticParams {
  std::vector<std::string> shapes = p15::SyntheticShapes();
  std::vector<p15::SyntheticColour> colours = p15::SyntheticColours();
  // Points per whole-shape cloud. Paper Table I: 19124 on average for the synthetic set.
  int points_per_object = 19124;
  // Where the shape's centre sits in the sensor frame (camera frame: x right, y down, z forward,
  // metres). The clouds are whole shapes, not views; 1 m in front keeps viewpoint-using baselines
  // (VFH) well defined. Not from the paper.
  double distance_m = 1.0;
  int examples_per_object = 5;  // paper: "5 examples of each object"
  std::vector<double> sigmas_mm = {0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0};  // paper Sec. VI-B
  std::vector<std::string> rotations = {"none", "random"};  // paper Fig. 4: with and without random rotations
  double train_sigma_mm = 0.0;  // the one training example per object: noise-free (paper gives no noise)
  // Voxelise each cloud once per run for all methods (p15_descriptor_cache.h; identical results).
  bool descriptor_cache = true;
  std::vector<p15::MethodEntry> methods;
};

Status ReadParams(const ExperimentSpec& spec, const Registries& registries, SyntheticParams* p) {
  const ConfigNode& root = spec.root;
  PB_ASSIGN_OR_RETURN(ConfigNode dataset, root.Child("dataset"));
  if (auto shapes = dataset.OptionalChild("shapes")) {
    PB_ASSIGN_OR_RETURN(p->shapes, shapes->AsStringList());
    const auto known = p15::SyntheticShapes();
    PB_ASSIGN_OR_RETURN(auto elements, shapes->Elements());
    for (size_t i = 0; i < p->shapes.size(); ++i) {
      if (std::find(known.begin(), known.end(), p->shapes[i]) == known.end()) {
        return elements[i].Error("unknown shape '" + p->shapes[i] + "'");
      }
    }
  }
  if (auto colours = dataset.OptionalChild("colours")) {
    PB_ASSIGN_OR_RETURN(auto names, colours->AsStringList());
    PB_ASSIGN_OR_RETURN(auto elements, colours->Elements());
    std::vector<p15::SyntheticColour> chosen;
    for (size_t i = 0; i < names.size(); ++i) {
      bool found = false;
      for (const auto& c : p15::SyntheticColours()) {
        if (c.name == names[i]) {
          chosen.push_back(c);
          found = true;
        }
      }
      if (!found) return elements[i].Error("unknown colour '" + names[i] + "'");
    }
    p->colours = chosen;
  }
  if (p->shapes.size() * p->colours.size() < 2) return dataset.Error("need at least two objects");
  PB_RETURN_IF_ERROR(dataset.Read("points_per_object", &p->points_per_object, 100, 1000000));
  PB_RETURN_IF_ERROR(dataset.Read("distance_m", &p->distance_m, 0.1, 100.0));
  PB_ASSIGN_OR_RETURN(ConfigNode protocol, root.Child("protocol"));
  PB_RETURN_IF_ERROR(protocol.Read("examples_per_object", &p->examples_per_object, 1, 1000));
  PB_RETURN_IF_ERROR(protocol.Read("sigmas_mm", &p->sigmas_mm));
  if (p->sigmas_mm.empty()) return protocol.Child("sigmas_mm").value().Error("list at least one noise level");
  for (double s : p->sigmas_mm) {
    if (!(s >= 0 && s <= 100)) return protocol.Child("sigmas_mm").value().Error("noise levels must be in [0, 100] mm");
  }
  PB_RETURN_IF_ERROR(protocol.Read("rotations", &p->rotations));
  for (const auto& r : p->rotations) {
    if (r != "none" && r != "random") return protocol.Child("rotations").value().Error("expected none or random, got '" + r + "'");
  }
  if (p->rotations.empty()) return protocol.Child("rotations").value().Error("list none and/or random");
  PB_RETURN_IF_ERROR(protocol.Read("train_sigma_mm", &p->train_sigma_mm, 0.0, 100.0));
  PB_RETURN_IF_ERROR(root.Read("descriptor_cache", &p->descriptor_cache));
  PB_ASSIGN_OR_RETURN(ConfigNode methods, root.Child("methods"));
  PB_ASSIGN_OR_RETURN(p->methods, p15::ReadMethods(methods, registries));
  return Status::Ok();
}

class SyntheticNoise final : public PlannedExperiment {
 public:
  SyntheticNoise(std::shared_ptr<const Registries> methods, const ExperimentSpec& spec, SyntheticParams params)
      : spec_(spec),
        params_(std::move(params)),
        methods_(std::move(methods)),
        cache_(params_.descriptor_cache ? std::make_shared<p15::DescriptorCache>() : nullptr),
        trained_(p15::Labels(params_.methods),
                 MethodsFromSpecs(methods_->classifiers, params_.methods, p15::HandCache(cache_))) {
    for (const auto& shape : params_.shapes) {
      for (const auto& colour : params_.colours) objects_.push_back({shape + "_" + colour.name, shape, colour.rgb});
    }
    for (const auto& rotation : params_.rotations) {
      for (double sigma : params_.sigmas_mm) {
        for (size_t o = 0; o < objects_.size(); ++o) {
          for (int e = 0; e < params_.examples_per_object; ++e) {
            tests_.push_back({rotation, sigma, o, e});
            ids_.push_back("rotation=" + rotation + "/sigma_mm=" + FormatGeneralC(sigma) + "/object=" + objects_[o].id +
                           "/example=" + std::to_string(e));
          }
        }
      }
    }
  }

  const std::vector<std::string>& TrialIds() const override { return ids_; }
  const kit::RowSchema* RowFields() const override { return &Rows().schema; }
  std::optional<std::vector<std::string>> MetricNames() const override {
    std::vector<std::string> names;
    for (const auto& m : params_.methods) {
      for (const auto& rotation : params_.rotations) {
        names.push_back(AccuracyName(m.label, rotation));
        for (double sigma : params_.sigmas_mm) names.push_back(AccuracyName(m.label, rotation, sigma));
      }
      names.push_back("shape_accuracy_pct/" + m.label);
    }
    return names;
  }

  std::vector<ResultRow> RunTrial(size_t index, WorkerContext& context) const override {
    const SyntheticRows& f = Rows();
    const TestCase& test = tests_[index];
    const Object& object = objects_[test.object];
    kit::TrialRows rows(ids_[index], {{f.common.truth.key(), object.id},
                                      {f.shape.key(), object.shape},
                                      {f.rotation.key(), test.rotation}});
    const Result<const ClassifierSet*> trained = Trained(context.stop());
    const Result<Cloud::Ptr> cloud = trained.ok() ? MakeCloud(object, ids_[index], test.sigma_mm, test.rotation == "random")
                                                  : Result<Cloud::Ptr>(trained.status());
    for (size_t m = 0; m < params_.methods.size(); ++m) {
      ResultRow row = rows.Start(params_.methods[m].label);
      f.entry.Set(params_.methods[m], &row);
      f.sigma_mm.Set(&row, test.sigma_mm);
      if (!cloud.ok()) {
        kit::MarkFailed(&row, cloud.status());
        rows.Add(std::move(row));
        continue;
      }
      Sample sample;
      sample.id = ids_[index];
      sample.cloud = *cloud;
      sample.seed = StreamSeed(spec_.seed, ids_[index], "method");
      const TimedClassification c = ClassifyTimed(*(**trained)[m], sample);
      if (kit::RecordOutcome(f.common, c, object.id, &row)) f.common.points.Set(&row, sample.cloud->size());
      rows.Add(std::move(row));
    }
    return rows.Take();
  }

  Status Aggregate(const std::vector<ResultRow>& rows, reports::ExperimentReport* report) const override {
    const kit::RowIndex by_rotation(rows, &Rows().rotation), all(rows);
    kit::MetricSink sink(report);
    AddFig4Table(by_rotation, report);
    AddFig4Charts(by_rotation, report);
    const std::map<std::string, double> mean_acc = AddMethodMetrics(by_rotation, all, &sink);
    std::vector<std::string> labels;
    for (const auto& o : objects_) labels.push_back(o.id);
    for (const auto& m : params_.methods) {
      PB_ASSIGN_OR_RETURN(
          reports::ConfusionMatrixFigure fig,
          p15::ConfusionOf("confusion_" + m.label,
                           "Confusion matrix, " + m.label + " (all noise levels and rotations; rows: truth)", labels,
                           rows, m.label, Rows().common));
      report->confusion_matrices.push_back(std::move(fig));
    }
    AddDescriptorClaims(mean_acc, report);
    AddVoschClaims(by_rotation, report);
    AddLsmVersusSvm(by_rotation, report);
    return Status::Ok();
  }

 private:
  struct Object {
    std::string id, shape;
    std::array<uint8_t, 3> rgb;
  };
  struct TestCase {
    std::string rotation;
    double sigma_mm;
    size_t object;
    int example;
  };

  Result<Cloud::Ptr> MakeCloud(const Object& object, const std::string& stream_id, double sigma_mm, bool rotate) const {
    PB_ASSIGN_OR_RETURN(auto points, p15::SampleShapeSurface(object.shape, params_.points_per_object,
                                                             StreamSeed(spec_.seed, stream_id, "surface_sampling")));
    if (rotate) {
      const Eigen::Matrix3f R = p15::UniformRotation(StreamSeed(spec_.seed, stream_id, "rotation"));
      for (auto& p : points) p = R * p;
    }
    if (sigma_mm > 0) AddIsotropicNoise(points, sigma_mm * 1e-3, StreamSeed(spec_.seed, stream_id, "gaussian_noise"));
    return p15::ColouredCloud(points, object.rgb, static_cast<float>(params_.distance_m));
  }

  // One training example per object (paper Sec. VI-B), trained once on the first trial; the others wait.
  Result<const ClassifierSet*> Trained(const StopToken& stop) const {
    return trained_.Get("all", [&] { return TrainingSamples(stop); }, "", stop);
  }

  Result<std::vector<LabeledSample>> TrainingSamples(const StopToken& stop) const {
    std::vector<LabeledSample> training;
    for (const auto& object : objects_) {
      const std::string id = "train/object=" + object.id;
      auto cloud = MakeCloud(object, id, params_.train_sigma_mm, false);
      if (!cloud.ok()) return cloud.status();
      Sample s;
      s.id = id;
      s.cloud = *cloud;
      s.seed = StreamSeed(spec_.seed, id, "method");
      training.push_back({s, object.id});
    }
    if (cache_) PB_RETURN_IF_ERROR(cache_->Prefetch(training, p15::FeatureParamsOf(params_.methods), 2, stop));
    return training;
  }

  // Accuracy (%) of `label` on the rows of one rotation and noise level; NaN without rows.
  double AccuracyAt(const kit::RowIndex& by_rotation, const std::string& label, const std::string& rotation,
                    double sigma) const {
    const kit::ValueField& s = Rows().sigma_mm;
    return p15::CountCorrect(kit::Where(by_rotation.Ok(label, rotation), s, sigma),
                             kit::Where(by_rotation.FailedRows(label, rotation), s, sigma), Rows().common.correct)
        .Pct();
  }

  // Fig. 4 in the paper's layout: accuracy (%) vs noise sigma, one column per method and rotation.
  void AddFig4Table(const kit::RowIndex& by_rotation, reports::ExperimentReport* report) const {
    reports::Table table{"fig4_accuracy", "Fig. 4: accuracy (%) vs. Gaussian noise sigma (mm)", {"sigma_mm"}, {}};
    for (const auto& rotation : params_.rotations) {
      for (const auto& m : params_.methods) table.columns.push_back(m.label + " (rotation=" + rotation + ")");
    }
    for (double sigma : params_.sigmas_mm) {
      std::vector<std::string> line = {FormatGeneralC(sigma)};
      for (const auto& rotation : params_.rotations) {
        for (const auto& m : params_.methods) line.push_back(p15::Fixed(AccuracyAt(by_rotation, m.label, rotation, sigma), 2));
      }
      table.rows.push_back(line);
    }
    report->tables.push_back(std::move(table));
  }

  void AddFig4Charts(const kit::RowIndex& by_rotation, reports::ExperimentReport* report) const {
    for (const auto& rotation : params_.rotations) {
      reports::LineChartFigure chart;
      chart.id = "fig4_accuracy_rotation_" + rotation;
      chart.title = std::string("Fig. 4: accuracy vs. noise, ") +
                    (rotation == "none" ? "test data not rotated" : "test data randomly rotated");
      chart.x_label = "noise sigma (mm)";
      chart.y_label = "accuracy (%)";
      for (const auto& m : params_.methods) {
        reports::LineSeries series;
        series.name = m.label;
        for (double sigma : params_.sigmas_mm) {
          const double acc = AccuracyAt(by_rotation, m.label, rotation, sigma);
          if (!std::isfinite(acc)) continue;
          series.x.push_back(sigma);
          series.y.push_back(acc);
        }
        chart.series.push_back(std::move(series));
      }
      report->line_charts.push_back(std::move(chart));
    }
  }

  // "accuracy_pct/<label>/rotation=<rotation>[/sigma_mm=<sigma>]": over every noise level, or at one.
  static std::string AccuracyName(const std::string& label, const std::string& rotation) {
    return "accuracy_pct/" + label + "/rotation=" + rotation;
  }
  static std::string AccuracyName(const std::string& label, const std::string& rotation, double sigma) {
    return AccuracyName(label, rotation) + "/sigma_mm=" + FormatGeneralC(sigma);
  }

  // Metrics: mean over noise levels per method and rotation, and each level; shape-only accuracy.
  // Returns the mean accuracy per "<label>/<rotation>".
  std::map<std::string, double> AddMethodMetrics(const kit::RowIndex& by_rotation, const kit::RowIndex& all,
                                                 kit::MetricSink* sink) const {
    const SyntheticRows& f = Rows();
    std::map<std::string, double> mean_acc;
    for (const auto& m : params_.methods) {
      for (const auto& rotation : params_.rotations) {
        const p15::AccuracyCount acc =
            p15::CountCorrect(by_rotation.Ok(m.label, rotation), by_rotation.FailedRows(m.label, rotation), f.common.correct);
        if (acc.n == 0) continue;
        mean_acc[m.label + "/" + rotation] = acc.Pct();
        sink->Add(AccuracyName(m.label, rotation), acc.Pct(), reports::Direction::kHigherIsBetter);
        for (double sigma : params_.sigmas_mm) {
          const double a = AccuracyAt(by_rotation, m.label, rotation, sigma);
          if (std::isfinite(a)) {
            sink->Add(AccuracyName(m.label, rotation, sigma), a, reports::Direction::kHigherIsBetter);
          }
        }
      }
      // Shape-only accuracy: right shape regardless of colour (shows GRSD2's colour blindness).
      const kit::RowRefs& ok = all.Ok(m.label);
      const size_t n = ok.size() + all.FailedRows(m.label).size();
      int right_shape = 0;
      for (const ResultRow* r : ok) {
        const std::string& predicted = f.common.predicted.Get(*r);
        right_shape += predicted.substr(0, predicted.find('_')) == f.shape.Get(*r);
      }
      if (n) sink->Add("shape_accuracy_pct/" + m.label, 100.0 * right_shape / n, reports::Direction::kHigherIsBetter);
    }
    return mean_acc;
  }

  // The paper's claims, checked per classifier and rotation: VOSCH has the best mean accuracy of the
  // four descriptors; GRSD2 stays near 1/7 (it is blind to colour: at most one of the colours of each
  // shape, 1 / number of colours; the check allows 2 points of slack).
  void AddDescriptorClaims(const std::map<std::string, double>& mean_acc, reports::ExperimentReport* report) const {
    const double grsd_cap = 100.0 / params_.colours.size();
    reports::Table claims{"fig4_claims", "Fig. 4 claims (mean accuracy over noise levels, %)",
                          {"classifier", "rotation", "best descriptor", "best %", "VOSCH %", "GRSD2 %",
                           "claim VOSCH best", "claim GRSD2 <= 1/colours (+ 2 pts)"},
                          {}};
    std::set<std::string> classifiers;
    for (const auto& m : params_.methods) classifiers.insert(m.classifier);
    for (const auto& c : classifiers) {
      for (const auto& rotation : params_.rotations) {
        std::string best;
        double best_acc = -1, vosch = NAN, grsd = NAN;
        for (const auto& m : params_.methods) {
          if (m.classifier != c) continue;
          auto it = mean_acc.find(m.label + "/" + rotation);
          if (it == mean_acc.end()) continue;
          if (it->second > best_acc) best_acc = it->second, best = m.descriptor;
          if (m.descriptor == "VOSCH") vosch = it->second;
          if (m.descriptor == "GRSD2") grsd = it->second;
        }
        if (best.empty()) continue;
        claims.rows.push_back({c, rotation, best, p15::Fixed(best_acc, 2), p15::Fixed(vosch, 2), p15::Fixed(grsd, 2),
                               std::isfinite(vosch) ? (vosch >= best_acc ? "holds" : "refuted") : "n/a",
                               std::isfinite(grsd) ? (grsd <= grsd_cap + 2.0 ? "holds" : "refuted") : "n/a"});
      }
    }
    report->tables.push_back(std::move(claims));
  }

  // "VOSCH best" with the kit's verdict (report claims): per classifier and rotation, VOSCH's accuracy
  // over every noise level above each other descriptor's.
  void AddVoschClaims(const kit::RowIndex& by_rotation, reports::ExperimentReport* report) const {
    auto count = [&](const std::string& label, const std::string& rotation) {
      return p15::CountCorrect(by_rotation.Ok(label, rotation), by_rotation.FailedRows(label, rotation),
                               Rows().common.correct);
    };
    for (const auto& vosch : params_.methods) {
      if (vosch.descriptor != "VOSCH") continue;
      for (const auto& other : params_.methods) {
        if (other.classifier != vosch.classifier || other.descriptor == "VOSCH") continue;
        for (const auto& rotation : params_.rotations) {
          report->claims.push_back(p15::ClaimHigherAccuracy(
              "fig4_vosch_above_" + p15::IdPart(other.descriptor) + "_" + p15::IdPart(vosch.classifier) + "_rotation_" +
                  rotation,
              "Fig. 4, Sec. VI-B: VOSCH is more accurate than " + other.descriptor + " (" + vosch.classifier +
                  ", rotation " + rotation + ", all noise levels)",
              vosch.label, count(vosch.label, rotation), other.label, count(other.label, rotation)));
        }
      }
    }
  }

  // Sec. VI-B: "LSM [is] slightly better than SVM at low noise levels, superseded by SVM as the noise
  // increases". Per descriptor and rotation: LSM - SVM (percentage points) at the lowest and the
  // highest noise level; the claim holds when LSM >= SVM at the lowest and SVM > LSM at the highest.
  void AddLsmVersusSvm(const kit::RowIndex& by_rotation, reports::ExperimentReport* report) const {
    const double sigma_low = *std::min_element(params_.sigmas_mm.begin(), params_.sigmas_mm.end());
    const double sigma_high = *std::max_element(params_.sigmas_mm.begin(), params_.sigmas_mm.end());
    reports::Table versus{"fig4_lsm_vs_svm",
                          "Fig. 4 claim: LSM slightly better than SVM at low noise, SVM better at high noise "
                          "(LSM - SVM accuracy, percentage points)",
                          {"descriptor", "rotation", "sigma low (mm)", "LSM - SVM at low", "sigma high (mm)",
                           "LSM - SVM at high", "claim"},
                          {}};
    auto difference = [&](const p15::MethodEntry& lsm, const p15::MethodEntry& svm, const std::string& rotation,
                          double sigma) {
      return AccuracyAt(by_rotation, lsm.label, rotation, sigma) - AccuracyAt(by_rotation, svm.label, rotation, sigma);
    };
    for (const auto& lsm : params_.methods) {
      if (lsm.classifier != "LSM") continue;
      for (const auto& svm : params_.methods) {
        if (svm.classifier != "SVM" || svm.descriptor != lsm.descriptor) continue;
        for (const auto& rotation : params_.rotations) {
          const double low = difference(lsm, svm, rotation, sigma_low), high = difference(lsm, svm, rotation, sigma_high);
          const std::string verdict = !std::isfinite(low) || !std::isfinite(high) ? "n/a"
                                      : low >= 0 && high < 0                       ? "holds"
                                                                                   : "refuted";
          versus.rows.push_back({lsm.descriptor, rotation, FormatGeneralC(sigma_low), p15::Fixed(low, 2),
                                 FormatGeneralC(sigma_high), p15::Fixed(high, 2), verdict});
        }
      }
    }
    if (!versus.rows.empty()) report->tables.push_back(std::move(versus));
  }

  ExperimentSpec spec_;
  SyntheticParams params_;
  std::shared_ptr<const Registries> methods_;    // the run's method registries
  std::shared_ptr<p15::DescriptorCache> cache_;  // null when descriptor_cache: false
  TrainedClassifierSets trained_;                // one set, "all": one training example per object
  std::vector<Object> objects_;
  std::vector<TestCase> tests_;
  std::vector<std::string> ids_;
};

}  // namespace

Result<std::unique_ptr<PlannedExperiment>> PlanP15SyntheticNoise(const ExperimentSpec& spec,
                                                                 const FamilyContext& context) {
  const Registries& registries = *context.methods;
  SyntheticParams params;
  PB_RETURN_IF_ERROR(ReadParams(spec, registries, &params));
  return std::unique_ptr<PlannedExperiment>(new SyntheticNoise(context.methods, spec, std::move(params)));
}

}  // namespace perceptbench::experiments
