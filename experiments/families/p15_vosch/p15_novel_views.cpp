// Family p15_novel_views (paper p15 Sec. VI-C3, Table III): table-top scenes of database objects seen
// from three substantially different viewpoints in five conditions ((a) textured, (b) textureless,
// (c) similar shapes, (d) altered lighting, (e) arbitrary rotations). Each view is segmented as the
// paper does ("a major horizontal planar surface", then object candidate clusters): RANSAC plane,
// points above it, Euclidean clustering (methods/common/tabletop_segmentation.h); every cluster is classified by models trained on the whole
// turntable database (as Table II's training accuracy). Ground truth of a cluster: the object whose
// rendered mask covers most of its points; an object with no cluster of its own is a failed row.
//
// Lighting (d): direction and ambient are RenderOptions; light colour and intensity are applied after
// rendering (p15_database.h ApplyLightColour: exact for the renderer's Lambertian white-light shading).
// LSM's c (paper: "tested all the choices ... 10, 20, ... and set the best one", i.e. chosen on the
// test data): list several LSM entries with the same descriptor and classifier; table3 reports the
// best of them per cell (as the paper), table3_fixed_c the entry named in fixed_entries (chosen in
// advance), table3_vs_paper both next to the paper's value; every entry also gets its own metrics.
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <mutex>
#include <set>

#include "datasets/core/rng.h"
#include "datasets/scenes/tabletop.h"
#include "experiments/families/method_specs.h"
#include "experiments/families/p15_vosch/p15_common.h"
#include "experiments/families/p15_vosch/p15_database.h"
#include "experiments/families/p15_vosch/p15_descriptor_cache.h"
#include "experiments/families/p15_vosch/p15_families.h"
#include "methods/common/tabletop_segmentation.h"
#include "renderers/sensors/kinect_model.h"
#include "renderers/views/organized_cloud.h"

namespace perceptbench::experiments {
namespace {

using reports::ResultRow;
using Clock = std::chrono::steady_clock;
using p15::Cloud;

struct Lighting {
  Eigen::Vector3f direction_cam = RenderOptions().light_dir_cam;  // from the light towards the scene
  float ambient = RenderOptions().ambient;
  float colour[3] = {1.f, 1.f, 1.f};  // light colour, linear multipliers
  float intensity = 1.f;
};

struct Condition {
  std::string name;   // snake_case, in trial ids
  std::string label;  // the paper's row, e.g. "(a) texture"
  std::vector<std::string> objects;  // database ids
  bool upright = true;               // false: a random stable resting face ("arbitrary rotations")
  Lighting lighting;
  // Whose random streams lay out the scene and draw the sensor noise (YAML "scene_of": another
  // condition's name; default its own). A control condition that names the condition it controls
  // sees the same objects in the same poses with the same noise and differs only in what it sets
  // (e.g. the lighting). Not in the paper.
  std::string scene_of;
};

struct Viewpoint {
  double azimuth_deg = 0;  // around the table centre, from world +x
  double height_m = 1.4;   // eye above the floor (robot head: 1.2-1.6 m)
  double distance_m = 0.9; // horizontal distance to the table centre
};

// The table-top segmentation of p15's views (the paper gives no values; all are choices):
TabletopSegmentationParams P15Tabletop() {
  TabletopSegmentationParams t;
  t.plane_distance_m = 0.01;     // RANSAC inlier threshold (Kinect noise at ~1 m is ~3 mm)
  t.plane_max_iterations = 200;  // RANSAC iterations
  t.plane_fit_stride = 1;        // the plane is fitted on every finite point ...
  t.optimize_plane = true;       // ... and refitted to its inliers (PCL SACSegmentation's default)
  t.height_arithmetic = PlaneHeightArithmetic::kFloat;
  t.min_height_m = 0.01;         // keep points this far above the plane ...
  t.max_height_m = std::numeric_limits<double>::infinity();  // ... at any height
  t.cluster_tolerance_m = 0.02;  // Euclidean clustering (2 cm: PCL's table-top tutorial value)
  t.min_cluster_points = 50;
  t.max_cluster_points = std::numeric_limits<int>::max();
  return t;
}

struct SegmentationParams {
  TabletopSegmentationParams tabletop = P15Tabletop();
  // An object with fewer visible pixels than this (at 640 x 480; scaled with the image area) is not a
  // test view: the paper tested objects it could see. Such trials are skipped, not counted. A choice.
  int min_visible_pixels = 300;
};

struct NovelParams {
  p15::DatabaseSpec database;
  p15::TurntableSpec turntable;  // the training acquisition (as Table II)
  std::vector<Condition> conditions;
  std::vector<Viewpoint> viewpoints = {{0, 1.4, 0.9}, {125, 1.25, 1.0}, {235, 1.55, 0.8}};
  int width = 640, height = 480;
  std::string noise = "kinect";
  SegmentationParams segmentation;
  // Voxelise each training view and test cluster once for all methods (p15_descriptor_cache.h).
  bool descriptor_cache = true;
  // Labels of the entry per (descriptor, classifier) that is fixed in advance (reported beside the
  // paper's best-c-on-the-test-data selection, table3_fixed_c); a group of one entry is its own.
  std::vector<std::string> fixed_entries;
  std::vector<p15::MethodEntry> methods;
};

Status ReadLighting(const ConfigNode& node, Lighting* l) {
  std::vector<double> v;
  PB_RETURN_IF_ERROR(node.Read("direction_cam", &v));
  if (!v.empty()) {
    if (v.size() != 3) return node.Child("direction_cam").value().Error("expected [x, y, z]");
    l->direction_cam = Eigen::Vector3f(v[0], v[1], v[2]);
    if (l->direction_cam.norm() < 1e-6) return node.Child("direction_cam").value().Error("must be non-zero");
    l->direction_cam.normalize();
  }
  double ambient = l->ambient;
  PB_RETURN_IF_ERROR(node.Read("ambient", &ambient, 0.0, 1.0));
  l->ambient = ambient;
  v.clear();
  PB_RETURN_IF_ERROR(node.Read("colour", &v));
  if (!v.empty()) {
    if (v.size() != 3) return node.Child("colour").value().Error("expected [r, g, b]");
    for (int k = 0; k < 3; ++k) {
      if (!(v[k] >= 0 && v[k] <= 4)) return node.Child("colour").value().Error("components must be in [0, 4]");
      l->colour[k] = v[k];
    }
  }
  double intensity = l->intensity;
  PB_RETURN_IF_ERROR(node.Read("intensity", &intensity, 0.0, 10.0));
  l->intensity = intensity;
  return Status::Ok();
}

Status ReadParams(const ExperimentSpec& spec, const Registries& registries, NovelParams* p,
                  const std::set<std::string>& known_ids) {
  const ConfigNode& root = spec.root;
  PB_ASSIGN_OR_RETURN(ConfigNode database, root.Child("database"));
  PB_RETURN_IF_ERROR(p15::ReadDatabaseSpec(database, &p->database));
  if (auto t = root.OptionalChild("turntable")) PB_RETURN_IF_ERROR(p15::ReadTurntableSpec(*t, &p->turntable));
  PB_ASSIGN_OR_RETURN(ConfigNode conditions, root.Child("conditions"));
  PB_ASSIGN_OR_RETURN(auto items, conditions.Elements());
  if (items.empty()) return conditions.Error("list at least one condition");
  for (const auto& item : items) {
    Condition c;
    PB_ASSIGN_OR_RETURN(ConfigNode name, item.Child("name"));
    PB_ASSIGN_OR_RETURN(c.name, name.AsString());
    c.label = c.name;
    PB_RETURN_IF_ERROR(item.Read("label", &c.label));
    PB_ASSIGN_OR_RETURN(ConfigNode objects, item.Child("objects"));
    PB_ASSIGN_OR_RETURN(c.objects, objects.AsStringList());
    if (c.objects.empty()) return objects.Error("list at least one object");
    PB_RETURN_IF_ERROR(item.Read("upright", &c.upright));
    if (auto l = item.OptionalChild("lighting")) PB_RETURN_IF_ERROR(ReadLighting(*l, &c.lighting));
    c.scene_of = c.name;
    if (auto of = item.OptionalChild("scene_of")) {
      PB_RETURN_IF_ERROR(item.Read("scene_of", &c.scene_of));
      const bool listed = std::any_of(p->conditions.begin(), p->conditions.end(),
                                      [&](const Condition& other) { return other.name == c.scene_of; });
      if (!listed) return of->Error("scene_of: '" + c.scene_of + "' is not a condition listed before this one");
    }
    for (const auto& other : p->conditions) {
      if (other.name == c.name) return name.Error("condition listed twice");
    }
    // Objects must be in the database (absent YCB meshes are reported at run time instead).
    (void)known_ids;
    p->conditions.push_back(std::move(c));
  }
  if (auto viewpoints = root.OptionalChild("viewpoints")) {
    PB_ASSIGN_OR_RETURN(auto vps, viewpoints->Elements());
    p->viewpoints.clear();
    for (const auto& vp : vps) {
      Viewpoint v;
      PB_RETURN_IF_ERROR(vp.Read("azimuth_deg", &v.azimuth_deg, -360.0, 360.0));
      PB_RETURN_IF_ERROR(vp.Read("height_m", &v.height_m, 0.8, 3.0));
      PB_RETURN_IF_ERROR(vp.Read("distance_m", &v.distance_m, 0.3, 5.0));
      p->viewpoints.push_back(v);
    }
    if (p->viewpoints.empty()) return viewpoints->Error("list at least one viewpoint");
  }
  if (auto camera = root.OptionalChild("camera")) {
    PB_RETURN_IF_ERROR(camera->Read("width", &p->width, 16, 4096));
    PB_RETURN_IF_ERROR(camera->Read("height", &p->height, 16, 4096));
    PB_RETURN_IF_ERROR(camera->Read("noise", &p->noise));
    if (p->noise != "kinect" && p->noise != "none") return camera->Child("noise").value().Error("expected kinect or none");
  }
  if (auto s = root.OptionalChild("segmentation")) {
    TabletopSegmentationParams& t = p->segmentation.tabletop;
    PB_RETURN_IF_ERROR(s->Read("plane_distance_m", &t.plane_distance_m, 1e-4, 1.0));
    PB_RETURN_IF_ERROR(s->Read("min_height_m", &t.min_height_m, 0.0, 1.0));
    PB_RETURN_IF_ERROR(s->Read("cluster_tolerance_m", &t.cluster_tolerance_m, 1e-3, 1.0));
    PB_RETURN_IF_ERROR(s->Read("min_cluster_points", &t.min_cluster_points, 1, 1000000));
    PB_RETURN_IF_ERROR(s->Read("min_visible_pixels", &p->segmentation.min_visible_pixels, 0, 10000000));
    const Status valid = t.Validate();
    if (!valid.ok()) return s->Error(valid.message());
  }
  PB_RETURN_IF_ERROR(root.Read("descriptor_cache", &p->descriptor_cache));
  PB_ASSIGN_OR_RETURN(ConfigNode methods, root.Child("methods"));
  PB_ASSIGN_OR_RETURN(p->methods, p15::ReadMethods(methods, registries));
  PB_RETURN_IF_ERROR(root.Read("fixed_entries", &p->fixed_entries));
  for (const auto& label : p->fixed_entries) {
    const auto it = std::find_if(p->methods.begin(), p->methods.end(), [&](const p15::MethodEntry& m) { return m.label == label; });
    if (it == p->methods.end()) return root.Child("fixed_entries").value().Error("'" + label + "' is not a method label");
    for (const auto& other : p->fixed_entries) {
      const auto jt = std::find_if(p->methods.begin(), p->methods.end(), [&](const p15::MethodEntry& m) { return m.label == other; });
      if (other != label && jt->descriptor == it->descriptor && jt->classifier == it->classifier) {
        return root.Child("fixed_entries").value().Error("'" + label + "' and '" + other + "' fix the same (descriptor, classifier) cell");
      }
    }
  }
  return Status::Ok();
}

// The segmented clusters of one scene view: database object id -> its cluster.
struct SegmentedView {
  Status status;
  std::map<std::string, Cloud::Ptr> clusters;
  std::map<std::string, int> visible_pixels;  // per object, in the mask
  int num_clusters = 0;
};

class NovelViews final : public PlannedExperiment {
 public:
  NovelViews(const ExperimentSpec& spec, NovelParams params, std::vector<p15::DatabaseObject> objects,
             std::vector<std::string> notes)
      : spec_(spec), params_(std::move(params)), objects_(std::move(objects)), notes_(std::move(notes)) {
    RegisterBuiltinMethods(registries_);
    if (params_.descriptor_cache) cache_ = std::make_shared<p15::DescriptorCache>();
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

  std::vector<ResultRow> RunTrial(size_t index, WorkerContext& context) const override {
    const Test& test = tests_[index];
    Status ready = EnsureTrained(context);
    const SegmentedView* view = nullptr;
    const bool absent = Find(test.object) == nullptr;
    if (ready.ok() && !absent) {
      view = Segmented(context, test.condition, test.viewpoint);
      ready = view->status;
    }
    Cloud::Ptr cluster;
    bool skipped = false;
    if (ready.ok() && absent) skipped = true;
    if (ready.ok() && !absent) {
      const int visible = view->visible_pixels.count(test.object) ? view->visible_pixels.at(test.object) : 0;
      const double area = double(params_.width) * params_.height / (640.0 * 480.0);
      skipped = visible < params_.segmentation.min_visible_pixels * area;
    }
    if (ready.ok() && !skipped) {
      auto it = view->clusters.find(test.object);
      if (it == view->clusters.end()) {
        ready = Status(StatusCode::kNotFound, "object not segmented as a cluster of its own (visible pixels: " +
                                                  std::to_string(view->visible_pixels.count(test.object) ? view->visible_pixels.at(test.object) : 0) + ")");
      } else {
        cluster = it->second;
      }
    }
    std::vector<ResultRow> rows;
    for (size_t m = 0; m < params_.methods.size(); ++m) {
      const auto& method = params_.methods[m];
      ResultRow row;
      row.trial_id = ids_[index];
      row.method = method.label;
      row.labels["truth"] = test.object;
      row.labels["condition"] = params_.conditions[test.condition].name;
      row.labels["descriptor"] = method.descriptor;
      row.labels["classifier"] = method.classifier;
      if (!ready.ok() || skipped) {
        row.status = skipped ? reports::RowStatus::kSkipped : reports::RowStatus::kFailed;
        row.message = !skipped ? ready.message()
                      : absent ? "object not in the database (a YCB mesh whose file is absent?)"
                               : "object (almost) hidden in this view: below segmentation.min_visible_pixels";
        rows.push_back(row);
        continue;
      }
      Sample sample;
      sample.id = ids_[index];
      sample.cloud = cluster;
      sample.seed = StreamSeed(spec_.seed, ids_[index], "method");
      row.values["points"] = cluster->size();
      const auto t0 = Clock::now();
      const ClassificationResult result = trained_[m]->Classify(sample);
      row.timings_ms["classify"] = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
      for (const auto& stage : result.times.stages) row.timings_ms["stage." + stage.stage] = stage.ms;
      if (!result.status.ok()) {
        row.status = reports::RowStatus::kFailed;
        row.message = result.status.message();
      } else {
        row.labels["predicted"] = result.TopLabel();
        row.values["correct"] = result.TopLabel() == test.object ? 1.0 : 0.0;
      }
      rows.push_back(row);
    }
    return rows;
  }

  Status Aggregate(const std::vector<ResultRow>& rows, reports::ExperimentReport* report) const override {
    std::vector<std::string> labels;
    for (const auto& o : objects_) labels.push_back(o.id);
    std::vector<std::string> descriptors, classifiers;
    for (const auto& m : params_.methods) {
      if (std::find(descriptors.begin(), descriptors.end(), m.descriptor) == descriptors.end()) descriptors.push_back(m.descriptor);
      if (std::find(classifiers.begin(), classifiers.end(), m.classifier) == classifiers.end()) classifiers.push_back(m.classifier);
    }
    auto acc = [&](const std::string& method, const std::string& condition) {
      return p15::AccuracyPct(rows, method, [&](const ResultRow& r) { return condition.empty() || r.labels.at("condition") == condition; });
    };
    // LSM's c (Sec. VI-C3): "we tested all the choices with a break for ten (10, 20, ...) as the
    // dimension of subspace c in LSM, and set the best one" -- the selection uses the TEST data. Each
    // cell (condition x classifier x descriptor, and the Total row on its own) reports the best entry
    // of its (descriptor, classifier) group on that cell's views (ties: the entry listed first); the
    // fixed entry of each group (fixed_entries, or the group's only entry) is reported beside it.
    struct Group {
      std::vector<std::string> entries;  // labels, in file order
      std::string fixed;                 // "" when no entry is marked fixed
    };
    std::map<std::pair<std::string, std::string>, Group> groups;
    for (const auto& m : params_.methods) {
      Group& g = groups[{m.descriptor, m.classifier}];
      g.entries.push_back(m.label);
      if (std::find(params_.fixed_entries.begin(), params_.fixed_entries.end(), m.label) != params_.fixed_entries.end()) {
        g.fixed = m.label;
      }
    }
    for (auto& [key, g] : groups) {
      if (g.fixed.empty() && g.entries.size() == 1) g.fixed = g.entries.front();
    }
    auto best_entry = [&](const Group& g, const std::string& cond) {
      std::string best;
      double best_acc = -1;
      for (const auto& label : g.entries) {
        const double a = acc(label, cond);
        if (std::isfinite(a) && a > best_acc) best_acc = a, best = label;
      }
      return best;
    };
    auto cell = [&](const std::string& label, const std::string& cond) {
      return label.empty() ? std::string("-") : p15::Fixed(acc(label, cond), 1);
    };
    // The paper's cells (paper.table: "<condition label>": {LSM: [per descriptor], SVM: [...]}).
    nlohmann::json paper_table = nlohmann::json::object();
    if (auto paper = spec_.root.OptionalChild("paper")) {
      if (auto t = paper->OptionalChild("table")) paper_table = nlohmann::json::parse(t->ToJsonText());
    }
    std::vector<std::string> paper_columns;
    if (paper_table.contains("columns") && paper_table["columns"].is_array()) {
      for (const auto& c : paper_table["columns"]) paper_columns.push_back(c.is_string() ? c.get<std::string>() : "");
    }
    auto paper_value = [&](const std::string& cond_label, const std::string& cl, const std::string& d) -> double {
      auto col = std::find(paper_columns.begin(), paper_columns.end(), d);
      if (col == paper_columns.end() || !paper_table.contains(cond_label)) return NAN;
      const auto& row = paper_table[cond_label];
      if (!row.is_object() || !row.contains(cl) || !row[cl].is_array()) return NAN;
      const size_t k = col - paper_columns.begin();
      return k < row[cl].size() && row[cl][k].is_number() ? row[cl][k].get<double>() : NAN;
    };

    std::vector<std::pair<std::string, std::string>> row_keys;
    for (const auto& c : params_.conditions) row_keys.push_back({c.name, c.label});
    row_keys.push_back({"", "Total"});
    reports::Table table{"table3",
                         "Table III: accuracy (%) on novel views, LSM's c chosen per cell on the test views (as the "
                         "paper; see table3_fixed_c for one c per descriptor fixed in advance)",
                         {"condition", "classifier"}, {}};
    reports::Table fixed{"table3_fixed_c",
                         "Table III with one entry per descriptor fixed in advance (fixed_entries: LSM c as Table II), "
                         "no selection on the test data",
                         {"condition", "classifier"}, {}};
    for (const auto& d : descriptors) table.columns.push_back(d), fixed.columns.push_back(d);
    reports::Table versus{"table3_vs_paper",
                          "Table III cell by cell: the paper's value, ours with c chosen on the test views (the "
                          "paper's protocol), ours with the fixed c, and the differences (ours - paper)",
                          {"condition", "classifier", "descriptor", "paper %", "ours best-c %", "best entry",
                           "diff best-c", "ours fixed-c %", "fixed entry", "diff fixed-c", "views"},
                          {}};
    for (const auto& [cond, cond_label] : row_keys) {
      for (const auto& cl : classifiers) {
        std::vector<std::string> line = {cond_label, cl}, fixed_line = {cond_label, cl};
        for (const auto& d : descriptors) {
          auto it = groups.find({d, cl});
          if (it == groups.end()) {
            line.push_back("-");
            fixed_line.push_back("-");
            continue;
          }
          const std::string best = best_entry(it->second, cond);
          line.push_back(cell(best, cond));
          fixed_line.push_back(cell(it->second.fixed, cond));
          const double paper = paper_value(cond_label, cl, d);
          const double ours_best = best.empty() ? NAN : acc(best, cond);
          const double ours_fixed = it->second.fixed.empty() ? NAN : acc(it->second.fixed, cond);
          int n = 0;
          if (!best.empty()) p15::AccuracyPct(rows, best, [&](const ResultRow& r) { return cond.empty() || r.labels.at("condition") == cond; }, &n);
          versus.rows.push_back({cond_label, cl, d, p15::Fixed(paper, 1), p15::Fixed(ours_best, 1), best.empty() ? "-" : best,
                                 p15::Fixed(ours_best - paper, 1), p15::Fixed(ours_fixed, 1),
                                 it->second.fixed.empty() ? "-" : it->second.fixed, p15::Fixed(ours_fixed - paper, 1),
                                 std::to_string(n)});
          // Metrics: "table3_pct/<descriptor>/<classifier>/<condition|total>" (best per cell) and
          // "table3_fixed_pct/..." (fixed entry).
          const std::string suffix = d + "/" + cl + "/" + (cond.empty() ? std::string("total") : cond);
          if (std::isfinite(ours_best)) p15::AddPctMetric("table3_pct/" + suffix, ours_best, report);
          if (std::isfinite(ours_fixed)) p15::AddPctMetric("table3_fixed_pct/" + suffix, ours_fixed, report);
        }
        table.rows.push_back(line);
        fixed.rows.push_back(fixed_line);
      }
    }
    report->tables.push_back(std::move(table));
    report->tables.push_back(std::move(fixed));
    report->tables.push_back(std::move(versus));

    // The paper's claims: VOSCH holds under arbitrary rotation (e) where the rotation-variant C3-HLAC
    // and ConVOSCH collapse (paper LSM: 100% vs 16.7%); VOSCH has the best total. Checked per
    // classifier, with the best-c selection and with the fixed c.
    reports::Table claims{"table3_claims", "Table III claims (accuracy %)",
                          {"claim", "classifier", "selection", "VOSCH", "C3-HLAC", "ConVOSCH", "GRSD2", "verdict"},
                          {}};
    auto group_acc = [&](const std::string& d, const std::string& cl, const std::string& cond, bool best) {
      auto it = groups.find({d, cl});
      if (it == groups.end()) return std::numeric_limits<double>::quiet_NaN();
      const std::string label = best ? best_entry(it->second, cond) : it->second.fixed;
      return label.empty() ? std::numeric_limits<double>::quiet_NaN() : acc(label, cond);
    };
    const bool has_rotation = std::any_of(params_.conditions.begin(), params_.conditions.end(),
                                          [](const Condition& c) { return !c.upright; });
    std::string rotation_condition;
    for (const auto& c : params_.conditions) {
      if (!c.upright && rotation_condition.empty()) rotation_condition = c.name;
    }
    for (const auto& cl : classifiers) {
      for (bool best : {true, false}) {
        for (int claim = 0; claim < 2; ++claim) {
          if (claim == 0 && !has_rotation) continue;
          const std::string cond = claim == 0 ? rotation_condition : "";
          const double v = group_acc("VOSCH", cl, cond, best), c3 = group_acc("C3-HLAC", cl, cond, best),
                       con = group_acc("ConVOSCH", cl, cond, best), g = group_acc("GRSD2", cl, cond, best);
          if (!std::isfinite(v)) continue;
          bool holds = true;
          for (double other : {c3, con, g}) holds = holds && (!std::isfinite(other) || v > other);
          claims.rows.push_back({claim == 0 ? "(e) arbitrary rotation: VOSCH above C3-HLAC and ConVOSCH (and GRSD2)"
                                            : "Total: VOSCH best of the four descriptors",
                                 cl, best ? "best c per cell (test data)" : "fixed c", p15::Fixed(v, 1),
                                 p15::Fixed(c3, 1), p15::Fixed(con, 1), p15::Fixed(g, 1), holds ? "holds" : "refuted"});
        }
      }
    }
    report->tables.push_back(std::move(claims));

    for (const auto& m : params_.methods) {
      for (const auto& c : params_.conditions) {
        const double a = acc(m.label, c.name);
        if (std::isfinite(a)) p15::AddPctMetric("accuracy_pct/" + m.label + "/" + c.name, a, report);
      }
      const double total = acc(m.label, "");
      if (std::isfinite(total)) p15::AddPctMetric("accuracy_pct/" + m.label + "/total", total, report);
      report->confusion_matrices.push_back(p15::MakeConfusion("confusion_" + m.label,
                                                              "Confusion matrix, " + m.label + " (all conditions; rows: truth)",
                                                              labels, rows, m.label, [](const ResultRow&) { return true; }));
    }
    // Segmentation summary.
    int segmented = 0, total = 0;
    for (const auto& r : rows) {
      if (r.method != params_.methods.front().label || r.status == reports::RowStatus::kSkipped) continue;
      ++total;
      segmented += r.values.count("points") > 0;
    }
    if (total) {
      reports::Metric seg;
      seg.name = "segmented_pct";
      seg.value = 100.0 * segmented / total;
      report->metrics.push_back(seg);
    }
    if (!notes_.empty()) {
      reports::Table n{"database_notes", "Database notes", {"note"}, {}};
      for (const auto& note : notes_) n.rows.push_back({note});
      report->tables.push_back(std::move(n));
    }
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
    SegmentedView view;
  };

  const p15::DatabaseObject* Find(const std::string& id) const {
    for (const auto& o : objects_) {
      if (o.id == id) return &o;
    }
    return nullptr;
  }

  // Trains every method on all turntable views of the database, once.
  Status EnsureTrained(WorkerContext& context) const {
    return train_once_.Run([&] { return Train(context); });
  }

  Status Train(WorkerContext& context) const {
    std::vector<LabeledSample> training;
    for (int k = 0; k < params_.turntable.ViewCount(); ++k) {
      for (const auto& o : objects_) {
        char id[200];
        std::snprintf(id, sizeof(id), "angle_deg=%03d/object=%s", static_cast<int>(std::lround(k * params_.turntable.step_deg)), o.id.c_str());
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
    if (cache_) cache_->Prefetch(training, p15::FeatureParamsOf(params_.methods), 2);
    for (const auto& m : params_.methods) {
      auto made = p15::CreateMethod(m, registries_, cache_);
      if (!made.ok()) return made.status();
      const Status s = (*made)->Train(training);
      if (!s.ok()) return s.WithContext("training " + m.label);
      trained_.push_back(std::move(made).value());
    }
    return Status::Ok();
  }

  const SegmentedView* Segmented(WorkerContext& context, size_t c, size_t v) const {
    ViewSlot& slot = *views_[c * params_.viewpoints.size() + v];
    std::lock_guard<std::mutex> lock(slot.mutex);
    if (!slot.done) {
      slot.done = true;
      slot.view = MakeSegmentedView(context, c, v);
    }
    return &slot.view;
  }

  SegmentedView MakeSegmentedView(WorkerContext& context, size_t c, size_t v) const {
    SegmentedView out;
    const Condition& cond = params_.conditions[c];
    std::vector<CadModel> models;
    for (const auto& id : cond.objects) {
      const p15::DatabaseObject* o = Find(id);
      if (!o) continue;  // absent from the database (e.g. YCB data missing): its trials are skipped
      CadModel m;
      m.id = o->id;
      m.category = o->id;
      m.mesh = o->mesh;
      models.push_back(m);
    }
    if (models.empty()) {
      out.status = InvalidInput("condition " + cond.name + ": none of its objects is in the database");
      return out;
    }
    TabletopSceneParams scene_params;
    scene_params.upright = cond.upright;
    auto scene = MakeTabletopScene(models, scene_params, StreamSeed(spec_.seed, "condition=" + cond.scene_of, "scene"));
    if (!scene.ok()) {
      out.status = scene.status().WithContext("condition " + cond.name);
      return out;
    }
    // Camera: robot-head viewpoint looking at the centroid of the objects.
    Eigen::Vector3d target = Eigen::Vector3d::Zero();
    for (const auto& inst : scene->objects) target += inst.T_world_obj.translation();
    target /= std::max<size_t>(1, scene->objects.size());
    const Viewpoint& vp = params_.viewpoints[v];
    const double az = vp.azimuth_deg * M_PI / 180.0;
    const Eigen::Vector3d eye(target.x() + vp.distance_m * std::cos(az), target.y() + vp.distance_m * std::sin(az), vp.height_m);
    const Pose T_world_cam = LookAt(eye, target, Eigen::Vector3d::UnitZ());

    auto renderer = context.GetRenderer();
    if (!renderer.ok()) {
      out.status = renderer.status();
      return out;
    }
    std::vector<RenderItem> items;
    std::map<uint16_t, std::string> instance_object;
    for (const auto& inst : scene->objects) {
      const p15::DatabaseObject* o = Find(inst.model_id);
      auto handle = context.UploadOnce("p15/" + o->id, *o->mesh);
      if (!handle.ok()) {
        out.status = handle.status();
        return out;
      }
      items.push_back({*handle, inst.T_world_obj, inst.instance_id});
      instance_object[inst.instance_id] = o->id;
    }
    const CadModel table = MakeTableModel(scene_params);
    for (const auto& support : scene->supports) {
      auto handle = context.UploadOnce("p15/table", *table.mesh);
      if (!handle.ok()) {
        out.status = handle.status();
        return out;
      }
      items.push_back({*handle, support.T_world_obj, support.instance_id});
    }
    RenderOptions options;
    options.mask = true;
    options.normals = params_.noise == "kinect";
    options.light_dir_cam = cond.lighting.direction_cam;
    options.ambient = cond.lighting.ambient;
    const CameraIntrinsics intrinsics = CameraIntrinsics::KinectV1(params_.width, params_.height);
    auto rendered = (*renderer)->Render(intrinsics, T_world_cam, items, options);
    if (!rendered.ok()) {
      out.status = rendered.status();
      return out;
    }
    const std::string stream = "condition=" + cond.scene_of + "/viewpoint=" + std::to_string(v);
    if (params_.noise == "kinect") {
      auto noisy = ApplyKinectNoise(*rendered, KinectNoiseParams{}, StreamSeed(spec_.seed, stream, "kinect_noise"));
      if (!noisy.ok()) {
        out.status = noisy.status();
        return out;
      }
      rendered = std::move(noisy);
    }
    p15::ApplyLightColour(cond.lighting.colour, cond.lighting.intensity, &rendered->rgb);
    for (int i = 0; i < static_cast<int>(rendered->mask.data.size()); ++i) {
      auto it = instance_object.find(rendered->mask.data[i]);
      if (it != instance_object.end() && rendered->depth.data[i] > 0) ++out.visible_pixels[it->second];
    }

    // Segmentation: dominant plane (RANSAC), points above it, Euclidean clusters.
    Cloud organized;
    ToOrganizedCloud(*rendered, &organized);
    const auto finite = std::count_if(organized.points.begin(), organized.points.end(), [](const auto& p) {
      return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
    });
    if (finite < 100) {
      out.status = InvalidInput("the view shows fewer than 100 points");
      return out;
    }
    auto segmented = SegmentTabletop(organized, params_.segmentation.tabletop);
    if (!segmented.ok()) {
      out.status = InternalError("no dominant plane found");
      return out;
    }
    const std::vector<std::vector<int>>& clusters = segmented->clusters;  // organized-cloud indices
    out.num_clusters = static_cast<int>(clusters.size());
    // Each cluster's truth: its majority object (> 50% of its points); per object keep its largest cluster.
    std::map<std::string, size_t> best_size;
    for (const auto& cl : clusters) {
      std::map<uint16_t, int> votes;
      for (int i : cl) ++votes[rendered->mask.data[i]];
      auto top = std::max_element(votes.begin(), votes.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
      auto obj = instance_object.find(top->first);
      if (obj == instance_object.end() || 2 * top->second <= static_cast<int>(cl.size())) continue;
      if (best_size.count(obj->second) && best_size[obj->second] >= cl.size()) continue;
      best_size[obj->second] = cl.size();
      auto c_cloud = std::make_shared<Cloud>();
      for (int i : cl) c_cloud->push_back(organized[i]);
      c_cloud->width = c_cloud->size();
      c_cloud->height = 1;
      c_cloud->is_dense = true;
      out.clusters[obj->second] = c_cloud;
    }
    return out;
  }

  ExperimentSpec spec_;
  NovelParams params_;
  std::vector<p15::DatabaseObject> objects_;
  std::vector<std::string> notes_;
  Registries registries_;
  std::shared_ptr<p15::DescriptorCache> cache_;  // null when descriptor_cache: false
  std::vector<Test> tests_;
  std::vector<std::string> ids_;
  std::vector<std::unique_ptr<ViewSlot>> views_;
  RunOnce train_once_;
  mutable std::vector<std::unique_ptr<ObjectClassifier>> trained_;
};

}  // namespace

Result<std::unique_ptr<PlannedExperiment>> PlanP15NovelViews(const ExperimentSpec& spec) {
  Registries registries;
  RegisterBuiltinMethods(registries);
  NovelParams params;
  PB_RETURN_IF_ERROR(ReadParams(spec, registries, &params, {}));
  std::vector<std::string> notes;
  PB_ASSIGN_OR_RETURN(auto objects, p15::BuildDatabase(params.database, spec.seed, &notes));
  return std::unique_ptr<PlannedExperiment>(new NovelViews(spec, std::move(params), std::move(objects), std::move(notes)));
}

}  // namespace perceptbench::experiments
