#include "experiments/families/p03_lidar_templates/p03_lidar_family.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>

#include "datasets/clouds/cloud_loader.h"
#include "datasets/core/rng.h"
#include "datasets/real/pcl_test_clouds.h"
#include "experiments/evaluators/classification_metrics.h"
#include "experiments/families/method_specs.h"
#include "experiments/families/p03_lidar_templates/lidar_segments.h"
#include "experiments/protocols/stratified_folds.h"
#include "methods/register_builtin.h"
#include "reports/text_format.h"

namespace perceptbench::experiments {
namespace {

using reports::FormatFixedC;
using reports::ResultRow;
using Clock = std::chrono::steady_clock;
using perceptbench::p03::Segment;

const std::set<std::string> kMergedClasses = {"trunk", "pole", "traffic_sign"};


// One training condition: field segments of the other folds, or CAD templates at a gap.
struct Condition {
  std::string name;   // "field" or "cad_gap0.50" (or "cad" for a single CAD condition)
  bool cad = false;
  perceptbench::p03::DomainGap gap;
  double gap_value = -1;  // the swept scalar; -1 when not swept
};

struct TableSpec {
  std::string kind, id, title;
  std::string method;                              // confusion
  std::vector<std::vector<std::optional<double>>> paper;  // confusion / grid / times matrix
  std::vector<std::vector<std::optional<double>>> paper_std;
  std::optional<double> paper_accuracy;
  std::vector<std::string> row_labels, column_labels;  // grid
  std::vector<std::vector<std::string>> cell_methods;  // grid: method label per cell ("" = x)
  std::vector<std::string> methods;                    // times, time_ratio
  std::map<std::string, double> paper_counts;          // template_counts / class_counts
  // time_ratio (Table V vs Table XII): the two training conditions compared, the paper's minutes of
  // each (one row per method, class order) and its template counts (Sec. V-B "an average of 251",
  // Table VII: 43).
  std::string field_condition = "field", cad_condition;
  std::vector<std::vector<std::optional<double>>> paper_cad;
  std::optional<double> paper_field_templates, paper_cad_templates;
};

struct RealCloudSpec {
  std::string name, label;
};

struct Params {
  perceptbench::p03::FieldParams field;
  perceptbench::p03::CadTemplateParams cad;
  int folds = 4;
  std::vector<Condition> conditions;
  std::vector<MethodSpec> methods;
  std::vector<TableSpec> tables;
  std::vector<RealCloudSpec> real_clouds;
};

Result<std::vector<std::optional<double>>> ReadOptionalRow(const ConfigNode& row) {
  PB_ASSIGN_OR_RETURN(auto items, row.Elements());
  std::vector<std::optional<double>> out;
  for (const auto& item : items) {
    if (item.yaml().IsNull() || (item.IsScalar() && item.yaml().Scalar() == "x")) {
      item.AcceptSubtree();
      out.push_back(std::nullopt);
    } else {
      PB_ASSIGN_OR_RETURN(double v, item.AsDouble());
      out.push_back(v);
    }
  }
  return out;
}

Result<std::vector<std::vector<std::optional<double>>>> ReadMatrix(const ConfigNode& node, size_t rows, size_t cols) {
  PB_ASSIGN_OR_RETURN(auto items, node.Elements());
  if (rows && items.size() != rows) return node.Error("expected " + std::to_string(rows) + " rows");
  std::vector<std::vector<std::optional<double>>> m;
  for (const auto& item : items) {
    PB_ASSIGN_OR_RETURN(auto row, ReadOptionalRow(item));
    if (cols && row.size() != cols) return item.Error("expected " + std::to_string(cols) + " values");
    m.push_back(std::move(row));
  }
  return m;
}

Status ReadClassMap(const ConfigNode& node, std::map<std::string, double>* out) {
  PB_ASSIGN_OR_RETURN(auto entries, node.Entries());
  const auto& classes = perceptbench::p03::UrbanClasses();
  for (const auto& [key, value] : entries) {
    if (std::find(classes.begin(), classes.end(), key) == classes.end()) {
      return value.Error("unknown class; expected one of car, pedestrian, tree, building, trunk, pole, traffic_sign");
    }
    PB_ASSIGN_OR_RETURN(double v, value.AsDouble(0, 1e6));
    (*out)[key] = v;
  }
  return Status::Ok();
}

Status ReadParams(const ExperimentSpec& spec, const Registries& registries, Params* p) {
  const ConfigNode& root = spec.root;
  namespace d = perceptbench::p03;
  if (auto field = root.OptionalChild("field")) {
    if (auto counts = field->OptionalChild("class_counts")) {
      std::map<std::string, double> c;
      PB_RETURN_IF_ERROR(ReadClassMap(*counts, &c));
      p->field.class_counts.clear();
      for (const auto& [k, v] : c) p->field.class_counts[k] = static_cast<int>(v);
    }
    PB_RETURN_IF_ERROR(field->Read("min_distance_m", &p->field.min_distance_m, 0.1, 100));
    PB_RETURN_IF_ERROR(field->Read("max_distance_m", &p->field.max_distance_m, 0.1, 100));
    PB_RETURN_IF_ERROR(field->Read("shape_variety", &p->field.shape_variety, 0, 0.89));
    PB_RETURN_IF_ERROR(field->Read("range_noise_sigma_m", &p->field.lidar.range_noise_sigma_m, 0, 1));
    PB_RETURN_IF_ERROR(field->Read("min_segment_points", &p->field.min_segment_points, 1, 100000));
    PB_RETURN_IF_ERROR(field->Read("scan_spacing_m", &p->field.scan_spacing_m, 0.01, 20));
    PB_RETURN_IF_ERROR(field->Read("sensor_height_m", &p->field.sensor_height_m, 0.01, 10));
    const Status s = p->field.Validate();
    if (!s.ok()) return field->Error(s.message());
  }
  p->cad.field_noise_sigma_m = p->field.lidar.range_noise_sigma_m;
  p->cad.sensor_height_m = p->field.sensor_height_m;
  if (auto cad = root.OptionalChild("cad")) {
    if (auto templates = cad->OptionalChild("templates")) {
      PB_ASSIGN_OR_RETURN(auto entries, templates->Entries());
      p->cad.recipes.clear();
      const auto& classes = d::UrbanClasses();
      for (const auto& [key, value] : entries) {
        if (std::find(classes.begin(), classes.end(), key) == classes.end()) return value.Error("unknown class");
        d::TemplateRecipe r;
        PB_RETURN_IF_ERROR(value.Read("models", &r.models, 0, 100));
        PB_RETURN_IF_ERROR(value.Read("views", &r.views, 1, 64));
        p->cad.recipes[key] = r;
      }
    }
    PB_RETURN_IF_ERROR(cad->Read("distance_m", &p->cad.distance_m, 1.01, 99));
    PB_RETURN_IF_ERROR(cad->Read("dense_step_deg", &p->cad.dense_step_deg, 0.011, 2));
    PB_RETURN_IF_ERROR(cad->Read("voxel_m", &p->cad.voxel_m, 0, 0.99));
    PB_RETURN_IF_ERROR(cad->Read("style_bias", &p->cad.style_bias, 0, 0.89));
    if (auto gap = cad->OptionalChild("gap")) {
      PB_RETURN_IF_ERROR(gap->Read("shape", &p->cad.gap.shape, 0, 1));
      PB_RETURN_IF_ERROR(gap->Read("density", &p->cad.gap.density, 0, 1));
      PB_RETURN_IF_ERROR(gap->Read("noise", &p->cad.gap.noise, 0, 1));
    }
    const Status s = p->cad.Validate();
    if (!s.ok()) return cad->Error(s.message());
  }
  std::string training = "field";
  // Not `protocol:`: the runner's generic protocol.folds would re-plan the family once per fold; this
  // family splits the folds itself (stratified, one data generation for all folds).
  if (auto evaluation = root.OptionalChild("evaluation")) {
    PB_RETURN_IF_ERROR(evaluation->Read("training", &training));
    if (training != "field" && training != "cad") {
      return evaluation->Child("training").value().Error("expected field or cad, got '" + training + "'");
    }
    PB_RETURN_IF_ERROR(evaluation->Read("folds", &p->folds, 2, 20));
  }
  if (auto sweep = root.OptionalChild("sweep")) {
    std::vector<double> gaps;
    PB_ASSIGN_OR_RETURN(ConfigNode gap_node, sweep->Child("gap"));
    PB_ASSIGN_OR_RETURN(gaps, gap_node.AsDoubleList());
    if (gaps.empty()) return gap_node.Error("list at least one gap value");
    for (double g : gaps) {
      if (!(g >= 0 && g <= 1)) return gap_node.Error("gap values must be in [0, 1]");
    }
    std::vector<std::string> components = {"shape", "density", "noise"};
    PB_RETURN_IF_ERROR(sweep->Read("components", &components));
    for (const auto& c : components) {
      if (c != "shape" && c != "density" && c != "noise") {
        return sweep->Child("components").value().Error("unknown component '" + c + "' (shape, density, noise)");
      }
    }
    bool field_reference = true;
    PB_RETURN_IF_ERROR(sweep->Read("field_reference", &field_reference));
    if (field_reference) p->conditions.push_back({"field", false, {}, -1});
    for (double g : gaps) {
      Condition c;
      c.cad = true;
      c.gap_value = g;
      c.gap = {0, 0, 0};
      for (const auto& comp : components) {
        if (comp == "shape") c.gap.shape = g;
        if (comp == "density") c.gap.density = g;
        if (comp == "noise") c.gap.noise = g;
      }
      c.name = "cad_gap" + FormatFixedC(g, 2);
      p->conditions.push_back(c);
    }
  } else if (training == "field") {
    p->conditions.push_back({"field", false, {}, -1});
  } else {
    p->conditions.push_back({"cad", true, p->cad.gap, -1});
  }

  PB_ASSIGN_OR_RETURN(ConfigNode methods, root.Child("methods"));
  PB_ASSIGN_OR_RETURN(p->methods, ReadMethodSpecs(methods, [&](const ConfigNode& item, MethodSpec* m) {
                        return CheckCreatable(registries.classifiers, *m, item);
                      }));
  auto known_method = [&](const std::string& label) {
    for (const auto& m : p->methods) {
      if (m.label == label) return true;
    }
    return false;
  };

  const size_t nc = d::UrbanClasses().size();
  if (auto tables = root.OptionalChild("tables")) {
    PB_ASSIGN_OR_RETURN(auto list, tables->Elements());
    for (const auto& t : list) {
      TableSpec ts;
      PB_ASSIGN_OR_RETURN(ConfigNode kind, t.Child("kind"));
      PB_ASSIGN_OR_RETURN(ts.kind, kind.AsString());
      PB_ASSIGN_OR_RETURN(ConfigNode id, t.Child("id"));
      PB_ASSIGN_OR_RETURN(ts.id, id.AsString());
      PB_RETURN_IF_ERROR(t.Read("title", &ts.title));
      if (ts.kind == "confusion") {
        PB_ASSIGN_OR_RETURN(ConfigNode method, t.Child("method"));
        PB_ASSIGN_OR_RETURN(ts.method, method.AsString());
        if (!known_method(ts.method)) return method.Error("no method with this label");
        if (auto paper = t.OptionalChild("paper")) {
          PB_ASSIGN_OR_RETURN(ts.paper, ReadMatrix(*paper, nc, nc));
        }
        if (auto acc = t.OptionalChild("paper_accuracy")) {
          PB_ASSIGN_OR_RETURN(double v, acc->AsDouble(0, 1));
          ts.paper_accuracy = v;
        }
      } else if (ts.kind == "accuracy_grid") {
        PB_ASSIGN_OR_RETURN(ConfigNode rows, t.Child("row_labels"));
        PB_ASSIGN_OR_RETURN(ts.row_labels, rows.AsStringList());
        PB_ASSIGN_OR_RETURN(ConfigNode cols, t.Child("column_labels"));
        PB_ASSIGN_OR_RETURN(ts.column_labels, cols.AsStringList());
        PB_ASSIGN_OR_RETURN(ConfigNode cells, t.Child("methods"));
        PB_ASSIGN_OR_RETURN(auto cell_rows, cells.Elements());
        if (cell_rows.size() != ts.row_labels.size()) return cells.Error("one row per row label");
        for (const auto& r : cell_rows) {
          PB_ASSIGN_OR_RETURN(auto names, r.AsStringList());
          if (names.size() != ts.column_labels.size()) return r.Error("one method label per column label");
          for (const auto& n : names) {
            if (n != "x" && !known_method(n)) return r.Error("no method with label '" + n + "'");
          }
          ts.cell_methods.push_back(names);
        }
        if (auto paper = t.OptionalChild("paper")) {
          PB_ASSIGN_OR_RETURN(ts.paper, ReadMatrix(*paper, ts.row_labels.size(), ts.column_labels.size()));
        }
        if (auto paper = t.OptionalChild("paper_std")) {
          PB_ASSIGN_OR_RETURN(ts.paper_std, ReadMatrix(*paper, ts.row_labels.size(), ts.column_labels.size()));
        }
      } else if (ts.kind == "times") {
        PB_ASSIGN_OR_RETURN(ConfigNode methods_node, t.Child("methods"));
        PB_ASSIGN_OR_RETURN(ts.methods, methods_node.AsStringList());
        for (const auto& n : ts.methods) {
          if (!known_method(n)) return methods_node.Error("no method with label '" + n + "'");
        }
        if (auto paper = t.OptionalChild("paper_minutes")) {
          PB_ASSIGN_OR_RETURN(ts.paper, ReadMatrix(*paper, ts.methods.size(), nc));
        }
      } else if (ts.kind == "time_ratio") {
        PB_ASSIGN_OR_RETURN(ConfigNode methods_node, t.Child("methods"));
        PB_ASSIGN_OR_RETURN(ts.methods, methods_node.AsStringList());
        if (ts.methods.empty()) return methods_node.Error("list at least one method");
        for (const auto& n : ts.methods) {
          if (!known_method(n)) return methods_node.Error("no method with label '" + n + "'");
        }
        PB_RETURN_IF_ERROR(t.Read("field_condition", &ts.field_condition));
        PB_ASSIGN_OR_RETURN(ConfigNode cad_node, t.Child("cad_condition"));
        PB_ASSIGN_OR_RETURN(ts.cad_condition, cad_node.AsString());
        auto known_condition = [&](const std::string& name, bool cad) {
          for (const auto& c : p->conditions) {
            if (c.name == name && c.cad == cad) return true;
          }
          return false;
        };
        if (!known_condition(ts.field_condition, false)) {
          return t.Error("field_condition '" + ts.field_condition + "' is not a field-trained condition of this experiment");
        }
        if (!known_condition(ts.cad_condition, true)) {
          return cad_node.Error("not a CAD-trained condition of this experiment (e.g. cad_gap1.00 in a sweep)");
        }
        if (auto paper = t.OptionalChild("paper_field_minutes")) {
          PB_ASSIGN_OR_RETURN(ts.paper, ReadMatrix(*paper, ts.methods.size(), nc));
        }
        if (auto paper = t.OptionalChild("paper_cad_minutes")) {
          PB_ASSIGN_OR_RETURN(ts.paper_cad, ReadMatrix(*paper, ts.methods.size(), nc));
        }
        if (auto n = t.OptionalChild("paper_field_templates")) {
          PB_ASSIGN_OR_RETURN(double v, n->AsDouble(1, 1e6));
          ts.paper_field_templates = v;
        }
        if (auto n = t.OptionalChild("paper_cad_templates")) {
          PB_ASSIGN_OR_RETURN(double v, n->AsDouble(1, 1e6));
          ts.paper_cad_templates = v;
        }
      } else if (ts.kind == "template_counts" || ts.kind == "class_counts") {
        if (auto paper = t.OptionalChild("paper")) PB_RETURN_IF_ERROR(ReadClassMap(*paper, &ts.paper_counts));
      } else {
        return kind.Error("expected confusion, accuracy_grid, times, time_ratio, template_counts or class_counts");
      }
      p->tables.push_back(std::move(ts));
    }
  }
  if (auto real = root.OptionalChild("real_clouds")) {
    PB_ASSIGN_OR_RETURN(auto list, real->Elements());
    for (const auto& r : list) {
      RealCloudSpec rc;
      PB_ASSIGN_OR_RETURN(ConfigNode name, r.Child("name"));
      PB_ASSIGN_OR_RETURN(rc.name, name.AsString());
      PB_ASSIGN_OR_RETURN(ConfigNode label, r.Child("label"));
      PB_ASSIGN_OR_RETURN(rc.label, label.AsString());
      const auto& classes = d::UrbanClasses();
      if (std::find(classes.begin(), classes.end(), rc.label) == classes.end()) return label.Error("unknown class");
      p->real_clouds.push_back(rc);
    }
  }
  return Status::Ok();
}

class P03LidarClassification final : public PlannedExperiment {
 public:
  P03LidarClassification(std::shared_ptr<const Registries> methods, const ExperimentSpec& spec, Params params)
      : spec_(spec), params_(std::move(params)) {
    methods_ = std::move(methods);
    // Segment ids and folds are known without generating any data.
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
    const bool prefix = params_.conditions.size() > 1;
    for (size_t c = 0; c < params_.conditions.size(); ++c) {
      for (int f = 0; f < params_.folds; ++f) {
        for (size_t s = 0; s < segment_ids_.size(); ++s) {
          if (folds_[s] != f) continue;
          std::string id = prefix ? "train=" + params_.conditions[c].name + "/" : "";
          id += "fold=" + std::to_string(f) + "/segment=" + segment_ids_[s];
          trials_.push_back({c, s, -1});
          ids_.push_back(id);
        }
      }
    }
    for (size_t r = 0; r < params_.real_clouds.size(); ++r) {
      size_t cad_condition = params_.conditions.size();
      for (size_t c = 0; c < params_.conditions.size(); ++c) {
        if (params_.conditions[c].cad) cad_condition = std::min(cad_condition, c);
      }
      if (cad_condition == params_.conditions.size()) cad_condition = 0;  // field-trained: use fold 0's training
      trials_.push_back({cad_condition, 0, static_cast<int>(r)});
      ids_.push_back("real=" + params_.real_clouds[r].name);
    }
  }

  const std::vector<std::string>& TrialIds() const override { return ids_; }

  std::vector<ResultRow> RunTrial(size_t index, WorkerContext& /*context*/) const override {
    const Trial& trial = trials_[index];
    const Condition& condition = params_.conditions[trial.condition];
    const bool real = trial.real >= 0;
    const std::string truth = real ? params_.real_clouds[trial.real].label : segment_labels_[trial.segment];
    const int fold = real ? 0 : folds_[trial.segment];
    auto base_row = [&](const MethodSpec& m) {
      ResultRow row;
      row.trial_id = ids_[index];
      row.method = m.label;
      row.labels["truth"] = truth;
      row.labels["fold"] = std::to_string(fold);
      row.labels["train"] = condition.name;
      row.labels["segment"] = real ? params_.real_clouds[trial.real].name : segment_ids_[trial.segment];
      return row;
    };
    auto status_rows = [&](const Status& s, reports::RowStatus status) {
      std::vector<ResultRow> rows;
      for (const auto& m : params_.methods) {
        ResultRow row = base_row(m);
        row.status = status;
        row.message = s.message();
        row.labels["predicted"] = "";
        rows.push_back(row);
      }
      return rows;
    };
    Sample sample;
    if (real) {
      auto loaded = LoadRealSample(params_.real_clouds[trial.real]);
      if (!loaded.ok()) {
        const bool absent = loaded.status().code() == StatusCode::kNotFound;
        return status_rows(loaded.status(), absent ? reports::RowStatus::kSkipped : reports::RowStatus::kFailed);
      }
      sample = std::move(loaded).value();
    } else {
      auto field = FieldSegments();
      if (!field.ok()) return status_rows(field.status(), reports::RowStatus::kFailed);
      sample = perceptbench::p03::ToSample((**field)[trial.segment], 0);
    }
    sample.seed = StreamSeed(spec_.seed, ids_[index], "method");
    auto trained = Trained(trial.condition, real ? -1 : fold);
    if (!trained.ok()) return status_rows(trained.status(), reports::RowStatus::kFailed);

    std::vector<ResultRow> rows;
    for (size_t m = 0; m < params_.methods.size(); ++m) {
      ResultRow row = base_row(params_.methods[m]);
      const auto t0 = Clock::now();
      const ClassificationResult result = (**trained)[m]->Classify(sample);
      row.timings_ms["classify"] = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
      for (const auto& stage : result.times.stages) row.timings_ms["stage." + stage.stage] = stage.ms;
      row.values["points"] = sample.cloud ? sample.cloud->size() : 0;
      if (!real) row.values["distance_m"] = distance_m_.empty() ? 0.0 : distance_m_[trial.segment];
      if (real && sample.cloud && !sample.cloud->empty()) {  // extents, to check the file's up axis
        Eigen::Vector3f lo = sample.cloud->points[0].getVector3fMap(), hi = lo;
        for (const auto& q : sample.cloud->points) {
          lo = lo.cwiseMin(q.getVector3fMap());
          hi = hi.cwiseMax(q.getVector3fMap());
        }
        row.values["extent_x_m"] = hi.x() - lo.x();
        row.values["extent_y_m"] = hi.y() - lo.y();
        row.values["extent_z_m"] = hi.z() - lo.z();
      }
      if (!result.status.ok()) {
        row.status = reports::RowStatus::kFailed;
        row.message = result.status.message();
        row.labels["predicted"] = "";
        rows.push_back(row);
        continue;
      }
      row.labels["predicted"] = result.TopLabel();
      if (!result.ranking.empty()) row.labels["nearest"] = result.ranking.front().nearest_id;
      row.values["correct"] = result.TopLabel() == truth ? 1.0 : 0.0;
      rows.push_back(row);
    }
    return rows;
  }

  Status Aggregate(const std::vector<ResultRow>& rows, reports::ExperimentReport* report) const override;

 private:
  struct Trial {
    size_t condition;
    size_t segment;
    int real;  // index into real_clouds, or -1
  };
  using Classifiers = std::vector<std::unique_ptr<ObjectClassifier>>;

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
        for (const auto& s : field_) distance_m_.push_back(s.distance_m);
      }
    }
    if (!field_status_.ok()) return field_status_;
    return &field_;
  }

  // The trained classifiers of (condition, test fold); fold -1 = real clouds (CAD: the templates;
  // field: the segments of every fold but 0).
  Result<const Classifiers*> Trained(size_t condition, int fold) const {
    const Condition& c = params_.conditions[condition];
    const std::string key = c.cad ? c.name : c.name + "/" + std::to_string(std::max(fold, 0));
    {
      std::lock_guard<std::mutex> lock(train_mutex_);
      auto it = trained_.find(key);
      if (it != trained_.end()) {
        if (!it->second.first.ok()) return it->second.first;
        return &it->second.second;
      }
    }
    std::vector<LabeledSample> training;
    if (c.cad) {
      auto params = params_.cad;
      params.gap = c.gap;
      auto templates = perceptbench::p03::MakeCadTemplates(params, spec_.seed);
      std::lock_guard<std::mutex> lock(train_mutex_);
      if (!templates.ok()) {
        trained_[key].first = templates.status().WithContext("CAD templates");
        return trained_[key].first;
      }
      for (const auto& t : *templates) training.push_back({perceptbench::p03::ToSample(t, 0), t.label});
    } else {
      PB_ASSIGN_OR_RETURN(const std::vector<Segment>* field, FieldSegments());
      for (size_t s = 0; s < field->size(); ++s) {
        if (folds_[s] != std::max(fold, 0)) training.push_back({perceptbench::p03::ToSample((*field)[s], 0), (*field)[s].label});
      }
    }
    std::lock_guard<std::mutex> lock(train_mutex_);
    auto it = trained_.find(key);  // another worker may have trained it meanwhile
    if (it != trained_.end()) {
      if (!it->second.first.ok()) return it->second.first;
      return &it->second.second;
    }
    auto& entry = trained_[key];
    if (c.cad) template_counts_[c.name] = CountLabels(training);
    for (const auto& m : params_.methods) {
      auto made = methods_->classifiers.Create(m.name, m.params);
      if (!made.ok()) return entry.first = made.status();
      const Status s = (*made)->Train(training);
      if (!s.ok()) return entry.first = s.WithContext("training " + m.label + " (" + key + ")");
      entry.second.push_back(std::move(made).value());
    }
    return &entry.second;
  }

  static std::map<std::string, int> CountLabels(const std::vector<LabeledSample>& samples) {
    std::map<std::string, int> n;
    for (const auto& s : samples) ++n[s.label];
    return n;
  }

  // A real outdoor cloud (PCL test data): metres, z up as shipped (car6, lamppost); the ground is taken
  // at the lowest point and the sensor placed at the origin of the file's frame.
  static Result<Sample> LoadRealSample(const RealCloudSpec& spec) {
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

  ExperimentSpec spec_;
  Params params_;
  std::shared_ptr<const Registries> methods_;  // the run's method registries
  std::vector<std::string> segment_ids_, segment_labels_;
  std::vector<int> folds_;
  std::vector<Trial> trials_;
  std::vector<std::string> ids_;

  mutable std::mutex data_mutex_;
  mutable bool field_done_ = false;
  mutable Status field_status_;
  mutable std::vector<Segment> field_;
  mutable std::vector<double> distance_m_;
  mutable std::mutex train_mutex_;
  mutable std::map<std::string, std::pair<Status, Classifiers>> trained_;
  mutable std::map<std::string, std::map<std::string, int>> template_counts_;
};

Status P03LidarClassification::Aggregate(const std::vector<ResultRow>& rows, reports::ExperimentReport* report) const {
  using reports::Direction;
  namespace d = perceptbench::p03;
  const auto& classes = d::UrbanClasses();
  const bool sweep = params_.conditions.size() > 1;

  struct Group {
    std::vector<std::string> truth, predicted;
    std::vector<int> fold;
    std::vector<double> classify_ms;
    std::map<std::string, std::vector<double>> ms_by_class;
  };
  // (condition, method label) -> samples; real-cloud rows separately.
  std::map<std::pair<std::string, std::string>, Group> groups;
  std::vector<const ResultRow*> real_rows;
  for (const auto& r : rows) {
    if (r.trial_id.rfind("real=", 0) == 0) {
      real_rows.push_back(&r);
      continue;
    }
    if (r.status == reports::RowStatus::kSkipped) continue;
    Group& g = groups[{r.labels.at("train"), r.method}];
    g.truth.push_back(r.labels.at("truth"));
    g.predicted.push_back(r.status == reports::RowStatus::kOk ? r.labels.at("predicted") : "");
    g.fold.push_back(std::stoi(r.labels.at("fold")));
    if (r.status == reports::RowStatus::kOk) {
      const double ms = r.timings_ms.at("classify");
      g.classify_ms.push_back(ms);
      g.ms_by_class[r.labels.at("truth")].push_back(ms);
    }
  }
  auto metric = [&](const std::string& name, double value, Direction dir, std::vector<double> repeats = {}) {
    reports::Metric m;
    m.name = name;
    m.value = value;
    m.direction = dir;
    m.is_timing = !repeats.empty();
    m.repeats = std::move(repeats);
    report->metrics.push_back(m);
  };
  auto median = [](std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
  };
  auto mean = [](const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return v.empty() ? 0.0 : s / v.size();
  };

  std::map<std::pair<std::string, std::string>, evaluators::FoldStats> stats;
  std::map<std::pair<std::string, std::string>, evaluators::ConfusionMatrix> matrices;
  for (const auto& [key, g] : groups) {
    const auto& [condition, label] = key;
    const std::string suffix = label + (sweep ? "/" + condition : "");
    PB_ASSIGN_OR_RETURN(auto cm, evaluators::MakeConfusionMatrix(classes, g.truth, g.predicted));
    const auto cr = evaluators::MakeClassificationReport(cm);
    const evaluators::FoldStats fs = evaluators::ComputeFoldStats(g.fold, g.truth, g.predicted, params_.folds);
    stats[key] = fs;
    metric("accuracy/" + suffix, fs.mean, Direction::kHigherIsBetter);
    metric("accuracy_std/" + suffix, fs.std, Direction::kLowerIsBetter);
    metric("pooled_accuracy/" + suffix, fs.pooled, Direction::kHigherIsBetter);
    metric("merged_accuracy/" + suffix, evaluators::MergedAccuracy(g.truth, g.predicted, kMergedClasses),
           Direction::kHigherIsBetter);
    metric("macro_f1/" + suffix, cr.macro.f1, Direction::kHigherIsBetter);
    if (!g.classify_ms.empty()) metric("classify_ms/" + suffix, median(g.classify_ms), Direction::kLowerIsBetter, g.classify_ms);
    if (!sweep) {
      reports::ConfusionMatrixFigure fig;
      fig.id = "confusion_" + label;
      fig.title = "Confusion matrix, " + label + " (rows: truth, columns: inferred; last column: failed)";
      fig.labels = classes;
      fig.labels.push_back("(none)");
      for (const auto& row : cm.counts) fig.counts.emplace_back(row.begin(), row.end());
      fig.counts.emplace_back(fig.labels.size(), 0.0);
      report->confusion_matrices.push_back(std::move(fig));
    }
    matrices[key] = std::move(cm);
  }
  const std::string first_condition = params_.conditions.front().name;

  for (const TableSpec& ts : params_.tables) {
    reports::Table table{ts.id, ts.title, {}, {}};
    if (ts.kind == "confusion") {
      auto it = matrices.find({first_condition, ts.method});
      if (it == matrices.end()) continue;
      const auto& cm = it->second;
      table.columns.push_back("truth \\ inferred");
      for (const auto& c : classes) table.columns.push_back(c);
      if (!ts.paper.empty()) {
        for (const auto& c : classes) table.columns.push_back("paper " + c);
      }
      table.columns.insert(table.columns.end(), {"recall ours", "recall paper", "recall diff"});
      for (size_t i = 0; i < classes.size(); ++i) {
        std::vector<std::string> row = {classes[i]};
        int64_t n = 0;
        for (size_t j = 0; j <= classes.size(); ++j) n += cm.counts[i][j];
        for (size_t j = 0; j < classes.size(); ++j) row.push_back(std::to_string(cm.counts[i][j]));
        double paper_n = 0, paper_tp = 0;
        if (!ts.paper.empty()) {
          for (size_t j = 0; j < classes.size(); ++j) {
            const double v = ts.paper[i][j].value_or(0);
            row.push_back(FormatFixedC(v, 0));
            paper_n += v;
            if (i == j) paper_tp = v;
          }
        }
        const double ours = n ? static_cast<double>(cm.counts[i][i]) / n : 0.0;
        row.push_back(FormatFixedC(ours, 2));
        if (paper_n > 0) {
          row.push_back(FormatFixedC(paper_tp / paper_n, 2));
          row.push_back(FormatFixedC(ours - paper_tp / paper_n, 2));
        } else {
          row.insert(row.end(), {"", ""});
        }
        table.rows.push_back(std::move(row));
      }
      const auto& fs = stats[{first_condition, ts.method}];
      std::vector<std::string> acc(table.columns.size(), "");
      acc[0] = "accuracy (fold mean (std) / pooled)";
      acc[1] = FormatFixedC(fs.mean, 2) + " (" + FormatFixedC(fs.std, 2) + ") / " + FormatFixedC(fs.pooled, 2);
      if (!ts.paper.empty() && ts.paper_accuracy) acc[1 + classes.size()] = FormatFixedC(*ts.paper_accuracy, 2);
      if (ts.paper_accuracy) acc.back() = FormatFixedC(fs.mean - *ts.paper_accuracy, 2);
      table.rows.push_back(acc);
    } else if (ts.kind == "accuracy_grid") {
      table.columns.push_back("");
      for (const auto& c : ts.column_labels) {
        table.columns.insert(table.columns.end(), {c + " ours", c + " paper", c + " diff"});
      }
      for (size_t i = 0; i < ts.row_labels.size(); ++i) {
        std::vector<std::string> row = {ts.row_labels[i]};
        for (size_t j = 0; j < ts.column_labels.size(); ++j) {
          const std::string& m = ts.cell_methods[i][j];
          auto it = stats.find({first_condition, m});
          const bool have = m != "x" && it != stats.end();
          row.push_back(have ? FormatFixedC(it->second.mean, 2) + " (" + FormatFixedC(it->second.std, 2) + ")" : "x");
          std::optional<double> paper = ts.paper.empty() ? std::nullopt : ts.paper[i][j];
          std::optional<double> paper_std = ts.paper_std.empty() ? std::nullopt : ts.paper_std[i][j];
          row.push_back(paper ? FormatFixedC(*paper, 2) + (paper_std ? " (" + FormatFixedC(*paper_std, 2) + ")" : "") : "x");
          row.push_back(have && paper ? FormatFixedC(it->second.mean - *paper, 2) : "");
        }
        table.rows.push_back(std::move(row));
      }
    } else if (ts.kind == "times") {
      table.columns.push_back("method");
      for (const auto& c : classes) table.columns.insert(table.columns.end(), {c + " ours (ms)", c + " paper (min)"});
      // Unit-free comparison (ours ms vs the paper's minutes otherwise do not compare): each row's
      // class mean over the last row's (icp_2d_eq2 in the p03 files; the paper: ICP 2D is "about as
      // fast" as 3D with field templates and ~34% faster with CAD templates).
      const std::string& ref = ts.methods.back();
      table.columns.insert(table.columns.end(), {"class mean ours (ms)", "class mean paper (min)", "/ " + ref + " ours",
                                                 "/ " + ref + " paper", "/ " + ref + " diff"});
      std::vector<double> ours_means, paper_means;
      for (size_t i = 0; i < ts.methods.size(); ++i) {
        auto it = groups.find({first_condition, ts.methods[i]});
        std::vector<std::string> row = {ts.methods[i]};
        double sum_ours = 0, sum_paper = 0;
        for (size_t j = 0; j < classes.size(); ++j) {
          double ours = 0;
          if (it != groups.end()) {
            auto c = it->second.ms_by_class.find(classes[j]);
            if (c != it->second.ms_by_class.end()) ours = mean(c->second);
          }
          const double paper = ts.paper.empty() ? 0.0 : ts.paper[i][j].value_or(0);
          sum_ours += ours;
          sum_paper += paper;
          row.push_back(FormatFixedC(ours, 1));
          row.push_back(ts.paper.empty() ? "" : FormatFixedC(paper, 1));
        }
        row.push_back(FormatFixedC(sum_ours / classes.size(), 1));
        row.push_back(ts.paper.empty() ? "" : FormatFixedC(sum_paper / classes.size(), 2));
        ours_means.push_back(sum_ours / classes.size());
        paper_means.push_back(sum_paper / classes.size());
        table.rows.push_back(std::move(row));
      }
      for (size_t i = 0; i < table.rows.size(); ++i) {
        const bool have = ours_means.back() > 0;
        const bool paper = !ts.paper.empty() && paper_means.back() > 0;
        const double ours = have ? ours_means[i] / ours_means.back() : 0.0;
        table.rows[i].push_back(have ? FormatFixedC(ours, 2) : "");
        table.rows[i].push_back(paper ? FormatFixedC(paper_means[i] / paper_means.back(), 2) : "");
        table.rows[i].push_back(have && paper ? FormatFixedC(ours - paper_means[i] / paper_means.back(), 2) : "");
      }
    } else if (ts.kind == "time_ratio") {
      // Table V vs Table XII: per class, time with CAD templates / time with field templates. The
      // ratio is unit-free, so ours (ms, C++, one machine, one run) and the paper's (minutes, Python,
      // two different CPUs) compare directly; both conditions come from this run.
      table.columns = {"method", "class", "field ours (ms)", "CAD ours (ms)", "ratio ours (CAD / field)",
                       "Table V paper (min)", "Table XII paper (min)", "ratio paper", "ratio diff"};
      auto ratio_row = [&](const std::string& method, const std::string& what, double field_ms, double cad_ms,
                           std::optional<double> paper_field, std::optional<double> paper_cad, int digits) {
        const double ours = field_ms > 0 ? cad_ms / field_ms : 0.0;
        std::vector<std::string> row = {method, what, FormatFixedC(field_ms, digits), FormatFixedC(cad_ms, digits), FormatFixedC(ours, 3)};
        const bool paper = paper_field && paper_cad && *paper_field > 0;
        row.push_back(paper_field ? FormatFixedC(*paper_field, 2) : "");
        row.push_back(paper_cad ? FormatFixedC(*paper_cad, 2) : "");
        row.push_back(paper ? FormatFixedC(*paper_cad / *paper_field, 3) : "");
        row.push_back(paper && field_ms > 0 ? FormatFixedC(ours - *paper_cad / *paper_field, 3) : "");
        table.rows.push_back(std::move(row));
        return ours;
      };
      for (size_t i = 0; i < ts.methods.size(); ++i) {
        auto f = groups.find({ts.field_condition, ts.methods[i]});
        auto c = groups.find({ts.cad_condition, ts.methods[i]});
        double field_sum = 0, cad_sum = 0, paper_field_sum = 0, paper_cad_sum = 0;
        for (size_t j = 0; j < classes.size(); ++j) {
          auto class_mean = [&](decltype(f) g) {
            if (g == groups.end()) return 0.0;
            auto v = g->second.ms_by_class.find(classes[j]);
            return v == g->second.ms_by_class.end() ? 0.0 : mean(v->second);
          };
          const double field_ms = class_mean(f), cad_ms = class_mean(c);
          std::optional<double> pf = ts.paper.empty() ? std::nullopt : ts.paper[i][j];
          std::optional<double> pc = ts.paper_cad.empty() ? std::nullopt : ts.paper_cad[i][j];
          field_sum += field_ms;
          cad_sum += cad_ms;
          paper_field_sum += pf.value_or(0);
          paper_cad_sum += pc.value_or(0);
          ratio_row(ts.methods[i], classes[j], field_ms, cad_ms, pf, pc, 1);
        }
        // The paper's "77% less time" is this row: 1 - (class mean of Table XII) / (class mean of Table V).
        const double ours = ratio_row(ts.methods[i], "class mean", field_sum / classes.size(), cad_sum / classes.size(),
                                      ts.paper.empty() ? std::nullopt : std::optional<double>(paper_field_sum / classes.size()),
                                      ts.paper_cad.empty() ? std::nullopt : std::optional<double>(paper_cad_sum / classes.size()), 1);
        if (f != groups.end() && c != groups.end()) metric("time_ratio/" + ts.methods[i], ours, Direction::kLowerIsBetter);
      }
      // Templates per test segment: field = the other folds' segments (mean over folds), CAD = the set.
      double field_templates = 0;
      for (int k = 0; k < params_.folds; ++k) {
        field_templates += static_cast<double>(std::count_if(folds_.begin(), folds_.end(), [&](int x) { return x != k; }));
      }
      field_templates /= params_.folds;
      double cad_templates = 0;
      {
        std::lock_guard<std::mutex> lock(train_mutex_);
        auto it = template_counts_.find(ts.cad_condition);
        if (it != template_counts_.end()) {
          for (const auto& [label, n] : it->second) cad_templates += n;
        }
      }
      if (cad_templates == 0) {  // this process did not train (merged shards): the recipe's count
        for (const auto& [label, r] : params_.cad.recipes) {
          cad_templates += static_cast<double>(d::KeptYaws(r, 0, params_.cad.yaw_count).size()) * r.models;
        }
      }
      ratio_row("(templates per segment)", "count, not ms", field_templates, cad_templates, ts.paper_field_templates,
                ts.paper_cad_templates, 1);
    } else if (ts.kind == "template_counts") {
      table.columns = {"class", "models", "views kept per model", "templates ours", "templates paper", "diff"};
      int total = 0, total_paper = 0;
      const std::string cad_name = [&] {
        for (const auto& c : params_.conditions) {
          if (c.cad) return c.name;
        }
        return std::string();
      }();
      std::map<std::string, int> counts;
      {
        std::lock_guard<std::mutex> lock(train_mutex_);
        auto it = template_counts_.find(cad_name);
        if (it != template_counts_.end()) counts = it->second;
      }
      for (const auto& c : classes) {
        auto r = params_.cad.recipes.find(c);
        if (r == params_.cad.recipes.end()) continue;
        // Counts from the templates actually trained on; the recipe when this process did not train.
        const int ours = counts.count(c) ? counts[c]
                                         : static_cast<int>(d::KeptYaws(r->second, 0, params_.cad.yaw_count).size()) *
                                               r->second.models;
        const int paper = ts.paper_counts.count(c) ? static_cast<int>(ts.paper_counts.at(c)) : 0;
        total += ours;
        total_paper += paper;
        table.rows.push_back({c, std::to_string(r->second.models), std::to_string(r->second.views), std::to_string(ours),
                              std::to_string(paper), std::to_string(ours - paper)});
      }
      table.rows.push_back({"total", "", "", std::to_string(total), std::to_string(total_paper),
                            std::to_string(total - total_paper)});
    } else if (ts.kind == "class_counts") {
      table.columns = {"class"};
      for (int f = 0; f < params_.folds; ++f) table.columns.push_back("fold " + std::to_string(f));
      table.columns.insert(table.columns.end(), {"total ours", "paper", "diff"});
      int total = 0, total_paper = 0;
      for (const auto& c : classes) {
        std::vector<int> per_fold(params_.folds, 0);
        for (size_t s = 0; s < segment_labels_.size(); ++s) {
          if (segment_labels_[s] == c) ++per_fold[folds_[s]];
        }
        std::vector<std::string> row = {c};
        int n = 0;
        for (int v : per_fold) {
          row.push_back(std::to_string(v));
          n += v;
        }
        const int paper = ts.paper_counts.count(c) ? static_cast<int>(ts.paper_counts.at(c)) : 0;
        row.insert(row.end(), {std::to_string(n), std::to_string(paper), std::to_string(n - paper)});
        total += n;
        total_paper += paper;
        table.rows.push_back(std::move(row));
      }
      std::vector<std::string> row(table.columns.size(), "");
      row[0] = "total";
      row[row.size() - 3] = std::to_string(total);
      row[row.size() - 2] = std::to_string(total_paper);
      row[row.size() - 1] = std::to_string(total - total_paper);
      table.rows.push_back(std::move(row));
    }
    report->tables.push_back(std::move(table));
  }

  // Every method, every condition: the headline numbers in one table.
  {
    reports::Table table{"summary", "Accuracy per method and training condition (fold mean (std), pooled, merged trunk+pole+sign)",
                         {"method", "training", "accuracy", "std", "pooled", "merged", "median ms / segment"}, {}};
    for (const auto& c : params_.conditions) {
      for (const auto& m : params_.methods) {
        auto it = groups.find({c.name, m.label});
        if (it == groups.end()) continue;
        const auto& fs = stats[{c.name, m.label}];
        table.rows.push_back({m.label, c.name, FormatFixedC(fs.mean, 3), FormatFixedC(fs.std, 3), FormatFixedC(fs.pooled, 3),
                              FormatFixedC(evaluators::MergedAccuracy(it->second.truth, it->second.predicted, kMergedClasses), 3),
                              FormatFixedC(median(it->second.classify_ms), 2)});
      }
    }
    report->tables.push_back(std::move(table));
  }

  if (sweep) {
    reports::LineChartFigure chart;
    chart.id = "accuracy_vs_gap";
    chart.title = "CAD-trained accuracy (fold mean) vs size of the field-vs-CAD gap; flat lines: field-trained";
    chart.x_label = "gap (0 = templates drawn like the field data, 1 = clean CAD domain)";
    chart.y_label = "accuracy";
    reports::Table table{"gap_sweep", "Accuracy (fold mean) per method vs gap; drop = field-trained minus CAD-trained",
                         {"method", "field-trained"}, {}};
    std::vector<double> xs;
    for (const auto& c : params_.conditions) {
      if (c.cad) {
        xs.push_back(c.gap_value);
        table.columns.push_back("gap " + FormatFixedC(c.gap_value, 2));
      }
    }
    table.columns.push_back("drop at largest gap");
    for (const auto& m : params_.methods) {
      reports::LineSeries s;
      s.name = m.label;
      std::vector<std::string> row = {m.label};
      std::optional<double> field;
      auto f = stats.find({"field", m.label});
      if (f != stats.end()) field = f->second.mean;
      row.push_back(field ? FormatFixedC(*field, 3) : "");
      double last = 0;
      for (const auto& c : params_.conditions) {
        if (!c.cad) continue;
        auto it = stats.find({c.name, m.label});
        if (it == stats.end()) {
          row.push_back("");
          continue;
        }
        s.x.push_back(c.gap_value);
        s.y.push_back(it->second.mean);
        last = it->second.mean;
        row.push_back(FormatFixedC(it->second.mean, 3));
      }
      row.push_back(field && !s.y.empty() ? FormatFixedC(*field - last, 3) : "");
      table.rows.push_back(std::move(row));
      if (!s.x.empty()) chart.series.push_back(std::move(s));
      if (field && !xs.empty()) {
        reports::LineSeries ref;
        ref.name = m.label + " (field-trained)";
        ref.x = {*std::min_element(xs.begin(), xs.end()), *std::max_element(xs.begin(), xs.end())};
        ref.y = {*field, *field};
        chart.series.push_back(std::move(ref));
      }
    }
    report->line_charts.push_back(std::move(chart));
    report->tables.push_back(std::move(table));
  }

  if (!params_.real_clouds.empty()) {
    reports::Table table{"real_clouds", "Sanity check: real outdoor clouds (PCL test data) classified",
                         {"cloud", "truth", "points", "extent x y z (m)"}, {}};
    for (const auto& m : params_.methods) table.columns.push_back(m.label);
    table.columns.push_back("note");
    for (const auto& rc : params_.real_clouds) {
      std::string note;
      std::vector<std::string> row = {rc.name, rc.label, "", ""};
      for (const ResultRow* r : real_rows) {
        if (r->labels.at("segment") != rc.name || !r->values.count("extent_x_m")) continue;
        row[2] = FormatFixedC(r->values.at("points"), 0);
        row[3] = FormatFixedC(r->values.at("extent_x_m"), 2) + " " + FormatFixedC(r->values.at("extent_y_m"), 2) + " " +
                 FormatFixedC(r->values.at("extent_z_m"), 2);
      }
      for (const auto& m : params_.methods) {
        std::string cell = "(no row)";
        for (const ResultRow* r : real_rows) {
          if (r->method != m.label || r->labels.at("segment") != rc.name) continue;
          if (r->status == reports::RowStatus::kOk) {
            cell = r->labels.at("predicted");
          } else {
            cell = reports::ToString(r->status);
            note = r->message;
          }
        }
        row.push_back(cell);
      }
      row.push_back(note);
      table.rows.push_back(std::move(row));
    }
    report->tables.push_back(std::move(table));
  }
  return Status::Ok();
}

}  // namespace

Result<std::unique_ptr<PlannedExperiment>> PlanP03LidarClassification(const ExperimentSpec& spec,
                                                                      const FamilyContext& context) {
  const Registries& registries = *context.methods;
  Params params;
  PB_RETURN_IF_ERROR(ReadParams(spec, registries, &params));
  return std::unique_ptr<PlannedExperiment>(new P03LidarClassification(context.methods, spec, std::move(params)));
}

}  // namespace perceptbench::experiments
