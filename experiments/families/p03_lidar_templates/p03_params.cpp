// The experiment-file keys of the p03 family (p03_lidar_family.h lists them), one reader per block.
#include <algorithm>

#include "experiments/families/p03_lidar_templates/p03_family.h"
#include "methods/register_builtin.h"
#include "reports/text_format.h"

namespace perceptbench::experiments::p03 {
namespace {

namespace d = perceptbench::p03;
using reports::FormatFixedC;

bool IsUrbanClass(const std::string& label) {
  const auto& classes = d::UrbanClasses();
  return std::find(classes.begin(), classes.end(), label) != classes.end();
}

Result<std::map<std::string, double>> ReadClassMap(const ConfigNode& node) {
  return ReadPublishedByName(node, d::UrbanClasses(), "class", 0, 1e6);
}

Status ReadField(const ConfigNode& root, d::FieldParams* field) {
  auto node = root.OptionalChild("field");
  if (!node) return Status::Ok();
  if (auto counts = node->OptionalChild("class_counts")) {
    PB_ASSIGN_OR_RETURN(auto c, ReadClassMap(*counts));
    field->class_counts.clear();
    for (const auto& [k, v] : c) field->class_counts[k] = static_cast<int>(v);
  }
  PB_RETURN_IF_ERROR(node->Read("min_distance_m", &field->min_distance_m, 0.1, 100));
  PB_RETURN_IF_ERROR(node->Read("max_distance_m", &field->max_distance_m, 0.1, 100));
  PB_RETURN_IF_ERROR(node->Read("shape_variety", &field->shape_variety, 0, 0.89));
  PB_RETURN_IF_ERROR(node->Read("range_noise_sigma_m", &field->lidar.range_noise_sigma_m, 0, 1));
  PB_RETURN_IF_ERROR(node->Read("min_segment_points", &field->min_segment_points, 1, 100000));
  PB_RETURN_IF_ERROR(node->Read("scan_spacing_m", &field->scan_spacing_m, 0.01, 20));
  PB_RETURN_IF_ERROR(node->Read("sensor_height_m", &field->sensor_height_m, 0.01, 10));
  const Status s = field->Validate();
  if (!s.ok()) return node->Error(s.message());
  return Status::Ok();
}

Status ReadCad(const ConfigNode& root, d::CadTemplateParams* cad) {
  auto node = root.OptionalChild("cad");
  if (!node) return Status::Ok();
  if (auto templates = node->OptionalChild("templates")) {
    PB_ASSIGN_OR_RETURN(auto entries, templates->Entries());
    cad->recipes.clear();
    for (const auto& [key, value] : entries) {
      if (!IsUrbanClass(key)) return value.Error("unknown class");
      d::TemplateRecipe r;
      PB_RETURN_IF_ERROR(value.Read("models", &r.models, 0, 100));
      PB_RETURN_IF_ERROR(value.Read("views", &r.views, 1, 64));
      cad->recipes[key] = r;
    }
  }
  PB_RETURN_IF_ERROR(node->Read("distance_m", &cad->distance_m, 1.01, 99));
  PB_RETURN_IF_ERROR(node->Read("dense_step_deg", &cad->dense_step_deg, 0.011, 2));
  PB_RETURN_IF_ERROR(node->Read("voxel_m", &cad->voxel_m, 0, 0.99));
  PB_RETURN_IF_ERROR(node->Read("style_bias", &cad->style_bias, 0, 0.89));
  if (auto gap = node->OptionalChild("gap")) {
    PB_RETURN_IF_ERROR(gap->Read("shape", &cad->gap.shape, 0, 1));
    PB_RETURN_IF_ERROR(gap->Read("density", &cad->gap.density, 0, 1));
    PB_RETURN_IF_ERROR(gap->Read("noise", &cad->gap.noise, 0, 1));
  }
  const Status s = cad->Validate();
  if (!s.ok()) return node->Error(s.message());
  return Status::Ok();
}

// `evaluation:`, not `protocol:`: the runner's generic protocol.folds would re-plan the family once per
// fold; this family splits the folds itself (stratified, one data generation for all folds).
Status ReadEvaluation(const ConfigNode& root, std::string* training, int* folds) {
  auto evaluation = root.OptionalChild("evaluation");
  if (!evaluation) return Status::Ok();
  PB_RETURN_IF_ERROR(evaluation->Read("training", training));
  if (*training != "field" && *training != "cad") {
    return evaluation->Child("training").value().Error("expected field or cad, got '" + *training + "'");
  }
  return evaluation->Read("folds", folds, 2, 20);
}

// `sweep:` over the domain gap: the field reference (optional) and one CAD condition per gap value.
Status ReadSweep(const ConfigNode& sweep, std::vector<Condition>* conditions) {
  PB_ASSIGN_OR_RETURN(ConfigNode gap_node, sweep.Child("gap"));
  PB_ASSIGN_OR_RETURN(std::vector<double> gaps, gap_node.AsDoubleList());
  if (gaps.empty()) return gap_node.Error("list at least one gap value");
  for (double g : gaps) {
    if (!(g >= 0 && g <= 1)) return gap_node.Error("gap values must be in [0, 1]");
  }
  std::vector<std::string> components = {"shape", "density", "noise"};
  PB_RETURN_IF_ERROR(sweep.Read("components", &components));
  for (const auto& c : components) {
    if (c != "shape" && c != "density" && c != "noise") {
      return sweep.Child("components").value().Error("unknown component '" + c + "' (shape, density, noise)");
    }
  }
  bool field_reference = true;
  PB_RETURN_IF_ERROR(sweep.Read("field_reference", &field_reference));
  if (field_reference) conditions->push_back({"field", false, {}, -1});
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
    conditions->push_back(c);
  }
  return Status::Ok();
}

Status ReadConditions(const ConfigNode& root, const std::string& training, P03Params* p) {
  if (auto sweep = root.OptionalChild("sweep")) return ReadSweep(*sweep, &p->conditions);
  if (training == "field") {
    p->conditions.push_back({"field", false, {}, -1});
  } else {
    p->conditions.push_back({"cad", true, p->cad.gap, -1});
  }
  return Status::Ok();
}

bool KnownMethod(const P03Params& p, const std::string& label) {
  return std::any_of(p.methods.begin(), p.methods.end(), [&](const MethodSpec& m) { return m.label == label; });
}

// `methods:` of a table: labels of this experiment's methods, at least one when `nonempty`.
Status ReadTableMethods(const ConfigNode& t, const P03Params& p, bool nonempty, TableSpec* ts) {
  PB_ASSIGN_OR_RETURN(ConfigNode node, t.Child("methods"));
  PB_ASSIGN_OR_RETURN(ts->methods, node.AsStringList());
  if (nonempty && ts->methods.empty()) return node.Error("list at least one method");
  for (const auto& n : ts->methods) {
    if (!KnownMethod(p, n)) return node.Error("no method with label '" + n + "'");
  }
  return Status::Ok();
}

Status ReadOptionalMatrix(const ConfigNode& t, const std::string& key, size_t rows, size_t cols,
                          PublishedMatrix* out) {
  if (auto paper = t.OptionalChild(key)) {
    PB_ASSIGN_OR_RETURN(*out, ReadPublishedMatrix(*paper, rows, cols));
  }
  return Status::Ok();
}

// The paper's accuracy of a confusion table is its paper.published value for "accuracy/<method>".
Status ReadConfusionTable(const ConfigNode& t, const P03Params& p, const std::vector<PublishedValue>& published,
                          TableSpec* ts) {
  const size_t nc = d::UrbanClasses().size();
  PB_ASSIGN_OR_RETURN(ConfigNode method, t.Child("method"));
  PB_ASSIGN_OR_RETURN(ts->method, method.AsString());
  if (!KnownMethod(p, ts->method)) return method.Error("no method with this label");
  PB_RETURN_IF_ERROR(ReadOptionalMatrix(t, "paper", nc, nc, &ts->paper));
  for (const PublishedValue& v : published) {
    if (v.metric == "accuracy/" + ts->method && v.value) ts->paper_accuracy = v.value;
  }
  return Status::Ok();
}

Status ReadGridTable(const ConfigNode& t, const P03Params& p, TableSpec* ts) {
  PB_ASSIGN_OR_RETURN(ConfigNode rows, t.Child("row_labels"));
  PB_ASSIGN_OR_RETURN(ts->row_labels, rows.AsStringList());
  PB_ASSIGN_OR_RETURN(ConfigNode cols, t.Child("column_labels"));
  PB_ASSIGN_OR_RETURN(ts->column_labels, cols.AsStringList());
  PB_ASSIGN_OR_RETURN(ConfigNode cells, t.Child("methods"));
  PB_ASSIGN_OR_RETURN(auto cell_rows, cells.Elements());
  if (cell_rows.size() != ts->row_labels.size()) return cells.Error("one row per row label");
  for (const auto& r : cell_rows) {
    PB_ASSIGN_OR_RETURN(auto names, r.AsStringList());
    if (names.size() != ts->column_labels.size()) return r.Error("one method label per column label");
    for (const auto& n : names) {
      if (n != "x" && !KnownMethod(p, n)) return r.Error("no method with label '" + n + "'");
    }
    ts->cell_methods.push_back(names);
  }
  const size_t nr = ts->row_labels.size(), nc = ts->column_labels.size();
  PB_RETURN_IF_ERROR(ReadOptionalMatrix(t, "paper", nr, nc, &ts->paper));
  return ReadOptionalMatrix(t, "paper_std", nr, nc, &ts->paper_std);
}

Status ReadOptionalCount(const ConfigNode& t, const std::string& key, std::optional<double>* out) {
  if (auto n = t.OptionalChild(key)) {
    PB_ASSIGN_OR_RETURN(double v, n->AsDouble(1, 1e6));
    *out = v;
  }
  return Status::Ok();
}

Status ReadTimeRatioTable(const ConfigNode& t, const P03Params& p, TableSpec* ts) {
  const size_t nc = d::UrbanClasses().size();
  PB_RETURN_IF_ERROR(ReadTableMethods(t, p, true, ts));
  PB_RETURN_IF_ERROR(t.Read("field_condition", &ts->field_condition));
  PB_ASSIGN_OR_RETURN(ConfigNode cad_node, t.Child("cad_condition"));
  PB_ASSIGN_OR_RETURN(ts->cad_condition, cad_node.AsString());
  const bool known = std::any_of(p.conditions.begin(), p.conditions.end(),
                                 [&](const Condition& c) { return c.name == ts->cad_condition && c.cad; });
  if (!known) return cad_node.Error("not a CAD-trained condition of this experiment (e.g. cad_gap1.00 in a sweep)");
  PB_RETURN_IF_ERROR(ReadOptionalMatrix(t, "paper_field_minutes", ts->methods.size(), nc, &ts->paper));
  PB_RETURN_IF_ERROR(ReadOptionalMatrix(t, "paper_cad_minutes", ts->methods.size(), nc, &ts->paper_cad));
  PB_RETURN_IF_ERROR(ReadOptionalCount(t, "paper_field_templates", &ts->paper_field_templates));
  return ReadOptionalCount(t, "paper_cad_templates", &ts->paper_cad_templates);
}

Result<TableSpec> ReadTable(const ConfigNode& t, const P03Params& p, const std::vector<PublishedValue>& published) {
  TableSpec ts;
  PB_ASSIGN_OR_RETURN(ConfigNode kind, t.Child("kind"));
  PB_ASSIGN_OR_RETURN(ts.kind, kind.AsString());
  PB_ASSIGN_OR_RETURN(ConfigNode id, t.Child("id"));
  PB_ASSIGN_OR_RETURN(ts.id, id.AsString());
  PB_RETURN_IF_ERROR(t.Read("title", &ts.title));
  if (ts.kind == "confusion") {
    PB_RETURN_IF_ERROR(ReadConfusionTable(t, p, published, &ts));
  } else if (ts.kind == "accuracy_grid") {
    PB_RETURN_IF_ERROR(ReadGridTable(t, p, &ts));
  } else if (ts.kind == "times") {
    PB_RETURN_IF_ERROR(ReadTableMethods(t, p, false, &ts));
    PB_RETURN_IF_ERROR(ReadOptionalMatrix(t, "paper_minutes", ts.methods.size(), d::UrbanClasses().size(), &ts.paper));
  } else if (ts.kind == "time_ratio") {
    PB_RETURN_IF_ERROR(ReadTimeRatioTable(t, p, &ts));
  } else if (ts.kind == "template_counts" || ts.kind == "class_counts") {
    if (auto paper = t.OptionalChild("paper")) {
      PB_ASSIGN_OR_RETURN(ts.paper_counts, ReadClassMap(*paper));
    }
  } else {
    return kind.Error("expected confusion, accuracy_grid, times, time_ratio, template_counts or class_counts");
  }
  return ts;
}

Status ReadRealClouds(const ConfigNode& root, std::vector<RealCloudSpec>* out) {
  auto real = root.OptionalChild("real_clouds");
  if (!real) return Status::Ok();
  PB_ASSIGN_OR_RETURN(auto list, real->Elements());
  for (const auto& r : list) {
    RealCloudSpec rc;
    PB_ASSIGN_OR_RETURN(ConfigNode name, r.Child("name"));
    PB_ASSIGN_OR_RETURN(rc.name, name.AsString());
    PB_ASSIGN_OR_RETURN(ConfigNode label, r.Child("label"));
    PB_ASSIGN_OR_RETURN(rc.label, label.AsString());
    if (!IsUrbanClass(rc.label)) return label.Error("unknown class");
    out->push_back(rc);
  }
  return Status::Ok();
}

}  // namespace

const std::set<std::string>& MergedClasses() {
  static const std::set<std::string> kMerged = {"trunk", "pole", "traffic_sign"};
  return kMerged;
}

Status ReadP03Params(const ExperimentSpec& spec, const Registries& registries, P03Params* p) {
  const ConfigNode& root = spec.root;
  PB_RETURN_IF_ERROR(ReadField(root, &p->field));
  p->cad.field_noise_sigma_m = p->field.lidar.range_noise_sigma_m;
  p->cad.sensor_height_m = p->field.sensor_height_m;
  PB_RETURN_IF_ERROR(ReadCad(root, &p->cad));
  std::string training = "field";
  PB_RETURN_IF_ERROR(ReadEvaluation(root, &training, &p->folds));
  PB_RETURN_IF_ERROR(ReadConditions(root, training, p));
  PB_ASSIGN_OR_RETURN(ConfigNode methods, root.Child("methods"));
  PB_ASSIGN_OR_RETURN(p->methods, ReadMethodSpecs(methods, [&](const ConfigNode& item, MethodSpec* m) {
                        return CheckCreatable(registries.classifiers, *m, item);
                      }));
  if (auto tables = root.OptionalChild("tables")) {
    PB_ASSIGN_OR_RETURN(auto list, tables->Elements());
    for (const auto& t : list) {
      PB_ASSIGN_OR_RETURN(TableSpec ts, ReadTable(t, *p, spec.published));
      p->tables.push_back(std::move(ts));
    }
  }
  return ReadRealClouds(root, &p->real_clouds);
}

}  // namespace perceptbench::experiments::p03
