#include "experiments/families/p14_gng/surface_reconstruction.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "datasets/core/rng.h"
#include "datasets/procedural/cad_library.h"
#include "experiments/evaluators/nearest_neighbor.h"
#include "experiments/families/p14_gng/network_picture.h"
#include "experiments/families/p14_gng/surface_metrics.h"
#include "experiments/families/method_specs.h"
#include "experiments/families/spec_readers.h"
#include "methods/register_builtin.h"
#include "renderers/sensors/kinect_model.h"
#include "renderers/views/unproject.h"
#include "renderers/views/view_sampling.h"

namespace perceptbench::experiments {
namespace {

using reports::Direction;
using reports::ResultRow;
using Clock = std::chrono::steady_clock;

std::string G(double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}
std::string Fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", digits, v);
  return buf;
}
std::string EpochKey(const std::string& trace, int epoch) {
  char buf[96];
  std::snprintf(buf, sizeof(buf), "%s@e%03d", trace.c_str(), epoch);
  return buf;
}

constexpr const char* kInputLabel = "input_points";  // the row scoring the input cloud itself


struct Params {
  std::vector<std::string> categories;
  int instances_per_category = 10;  // p14 Sec. IV-A: 10 instances per category
  ViewSamplingParams view;          // instance v uses pose v % view.count
  int width = 640, height = 480;    // Kinect v1 native resolution
  int max_points = 1000;            // p14 Sec. IV-A: "not more than 1000 points"
  std::string noise = "kinect";     // none | kinect | gaussian
  double gaussian_sigma_mm = 1.0;
  std::vector<double> added_sigma_mm;  // empty = no dimension (0)
  std::string sweep_param;
  std::vector<double> sweep_values;
  std::vector<int> trace_epochs;
  bool ground_truth = false;
  bool score_input = false;  // ground_truth.score_input: also score the input points themselves (row "input_points")
  p14::SurfaceScoreOptions score;
  std::set<std::string> picture_methods;
  p14::PictureOptions picture;
  bool picture_points = true;
  std::string published_curve_name;
  std::vector<double> published_x, published_y;
  std::vector<MethodSpec> methods;
};

nlohmann::json ParamsFor(const MethodSpec& m, const Params& p, size_t sweep_index) {
  nlohmann::json j = m.params;
  if (!p.sweep_param.empty()) {
    const double v = p.sweep_values[sweep_index];
    if (v == std::floor(v) && std::abs(v) < 1e9) {
      j[p.sweep_param] = static_cast<long long>(v);
    } else {
      j[p.sweep_param] = v;
    }
  }
  return j;
}

Status ReadParams(const ExperimentSpec& spec, const Registries& registries, Params* p) {
  const ConfigNode& root = spec.root;
  PB_ASSIGN_OR_RETURN(ConfigNode dataset, root.Child("dataset"));
  std::string kind = "procedural";
  PB_RETURN_IF_ERROR(dataset.Read("kind", &kind));
  if (kind != "procedural") {
    return dataset.Child("kind").value().Error("surface_reconstruction supports dataset kind 'procedural' only");
  }
  PB_ASSIGN_OR_RETURN(ConfigNode categories, dataset.Child("categories"));
  PB_ASSIGN_OR_RETURN(p->categories, ReadCategories(categories));
  if (p->categories.empty()) return categories.Error("list at least one category");
  PB_RETURN_IF_ERROR(dataset.Read("instances_per_category", &p->instances_per_category, 1, 1000));
  p->view.kind = ViewKind::kYawRing;
  p->view.count = 10;
  p->view.elevation_deg = 35.0;  // a table-top robot's look-down angle (not given by p14; a choice)
  p->view.radius_m = 1.0;        // metres; inside the Kinect's 0.5-4 m range (not given; a choice)
  if (auto v = root.OptionalChild("view")) PB_RETURN_IF_ERROR(ReadViewSampling(*v, &p->view));
  if (Status s = p->view.Validate(); !s.ok()) return root.Child("view").value().Error(s.message());
  if (auto camera = root.OptionalChild("camera")) PB_RETURN_IF_ERROR(ReadCameraSize(*camera, &p->width, &p->height));
  PB_RETURN_IF_ERROR(root.Read("max_points", &p->max_points, 10, 1000000));
  if (auto noise = root.OptionalChild("noise")) {
    PB_RETURN_IF_ERROR(noise->Read("model", &p->noise));
    if (p->noise != "none" && p->noise != "kinect" && p->noise != "gaussian") {
      return noise->Child("model").value().Error("expected none, kinect or gaussian, got '" + p->noise + "'");
    }
    PB_RETURN_IF_ERROR(noise->Read("sigma_mm", &p->gaussian_sigma_mm, 0.0, 100.0));
    PB_RETURN_IF_ERROR(noise->Read("added_sigma_mm", &p->added_sigma_mm));
    for (double s : p->added_sigma_mm) {
      if (!(s >= 0 && s <= 200)) return noise->Child("added_sigma_mm").value().Error("each value must be in [0, 200] mm");
    }
    if (std::set<double>(p->added_sigma_mm.begin(), p->added_sigma_mm.end()).size() != p->added_sigma_mm.size()) {
      return noise->Child("added_sigma_mm").value().Error("duplicate value");
    }
  }
  if (auto sweep = root.OptionalChild("sweep")) {
    PB_ASSIGN_OR_RETURN(ConfigNode param, sweep->Child("param"));
    PB_ASSIGN_OR_RETURN(p->sweep_param, param.AsString());
    PB_ASSIGN_OR_RETURN(ConfigNode values, sweep->Child("values"));
    PB_ASSIGN_OR_RETURN(p->sweep_values, values.AsDoubleList());
    if (p->sweep_values.empty()) return values.Error("list at least one value");
    if (std::set<double>(p->sweep_values.begin(), p->sweep_values.end()).size() != p->sweep_values.size()) {
      return values.Error("duplicate value");
    }
  }
  if (auto epochs = root.OptionalChild("trace_epochs")) {
    PB_ASSIGN_OR_RETURN(auto list, epochs->AsDoubleList());
    for (double e : list) {
      if (!(e >= 1 && e <= 100000 && e == std::floor(e))) return epochs->Error("epochs are integers >= 1");
      p->trace_epochs.push_back(int(e));
    }
    if (!std::is_sorted(p->trace_epochs.begin(), p->trace_epochs.end()) ||
        std::adjacent_find(p->trace_epochs.begin(), p->trace_epochs.end()) != p->trace_epochs.end()) {
      return epochs->Error("epochs must be strictly increasing");
    }
  }
  if (auto gt = root.OptionalChild("ground_truth")) {
    p->ground_truth = true;
    PB_RETURN_IF_ERROR(gt->Read("enabled", &p->ground_truth));
    PB_RETURN_IF_ERROR(gt->Read("score_input", &p->score_input));
    p->score_input = p->score_input && p->ground_truth;
    double tol_mm = p->score.coverage_tolerance_m * 1e3, spacing_mm = p->score.sample_spacing_m * 1e3;
    PB_RETURN_IF_ERROR(gt->Read("coverage_tolerance_mm", &tol_mm, 0.01, 500.0));
    PB_RETURN_IF_ERROR(gt->Read("sample_spacing_mm", &spacing_mm, 0.1, 100.0));
    p->score.coverage_tolerance_m = tol_mm * 1e-3;
    p->score.sample_spacing_m = spacing_mm * 1e-3;
  }
  if (auto pictures = root.OptionalChild("pictures")) {
    std::vector<std::string> labels;
    PB_RETURN_IF_ERROR(pictures->Read("methods", &labels));
    p->picture_methods.insert(labels.begin(), labels.end());
    PB_RETURN_IF_ERROR(pictures->Read("width", &p->picture.width, 16, 4096));
    PB_RETURN_IF_ERROR(pictures->Read("height", &p->picture.height, 16, 4096));
    PB_RETURN_IF_ERROR(pictures->Read("yaw_deg", &p->picture.yaw_deg, -90.0, 90.0));
    PB_RETURN_IF_ERROR(pictures->Read("points", &p->picture_points));
  }
  if (auto curve = root.OptionalChild("published_curve")) {
    PB_RETURN_IF_ERROR(curve->Read("name", &p->published_curve_name));
    PB_ASSIGN_OR_RETURN(ConfigNode x, curve->Child("x"));
    PB_ASSIGN_OR_RETURN(p->published_x, x.AsDoubleList());
    PB_ASSIGN_OR_RETURN(ConfigNode y, curve->Child("y"));
    PB_ASSIGN_OR_RETURN(p->published_y, y.AsDoubleList());
    if (p->published_x.size() != p->published_y.size()) return y.Error("x and y differ in length");
  }
  PB_ASSIGN_OR_RETURN(ConfigNode methods, root.Child("methods"));
  PB_ASSIGN_OR_RETURN(p->methods, ReadMethodSpecs(methods, [&](const ConfigNode& item, MethodSpec* m) {
                        // Create once per sweep value so an unknown name or a bad (swept) param fails
                        // before any work.
                        for (size_t s = 0; s < std::max<size_t>(1, p->sweep_values.size()); ++s) {
                          const nlohmann::json params = ParamsFor(*m, *p, s);
                          PB_RETURN_IF_ERROR(CheckCreatable(registries.surface_reconstructors, *m, item, &params));
                        }
                        return Status::Ok();
                      }));
  for (const auto& label : p->picture_methods) {
    bool found = false;
    for (const auto& m : p->methods) found = found || m.label == label;
    if (!found) return root.Child("pictures").value().Error("pictures.methods names unknown label '" + label + "'");
  }
  return Status::Ok();
}

class SurfaceReconstruction final : public PlannedExperiment {
 public:
  SurfaceReconstruction(const ExperimentSpec& spec, Params params) : spec_(spec), p_(std::move(params)) {
    RegisterBuiltinMethods(registries_);
    row_methods_ = p_.methods;
    if (p_.score_input) row_methods_.push_back(MethodSpec{"-", kInputLabel, {}});
    poses_ = SampleViews(p_.view).value();
    const size_t noises = std::max<size_t>(1, p_.added_sigma_mm.size());
    const size_t sweeps = std::max<size_t>(1, p_.sweep_values.size());
    for (size_t s = 0; s < sweeps; ++s) {
      std::vector<std::unique_ptr<SurfaceReconstructor>> ms;
      for (const auto& m : p_.methods) ms.push_back(registries_.surface_reconstructors.Create(m.name, ParamsFor(m, p_, s)).value());
      methods_.push_back(std::move(ms));
    }
    for (size_t n = 0; n < noises; ++n) {
      for (size_t s = 0; s < sweeps; ++s) {
        for (const auto& category : p_.categories) {
          for (int v = 0; v < p_.instances_per_category; ++v) {
            Trial t{category, v, n, s, ""};
            if (!p_.added_sigma_mm.empty()) t.group += "added_sigma_mm=" + G(p_.added_sigma_mm[n]);
            if (!p_.sweep_values.empty()) {
              t.group += (t.group.empty() ? "" : "/") + p_.sweep_param + "=" + G(p_.sweep_values[s]);
            }
            trials_.push_back(t);
            ids_.push_back((t.group.empty() ? "" : t.group + "/") + "model=" + procedural::CadModelId(category, v));
          }
        }
        groups_.push_back(trials_.back().group);
      }
    }
  }

  const std::vector<std::string>& TrialIds() const override { return ids_; }

  std::vector<ResultRow> RunTrial(size_t index, WorkerContext& context) const override {
    const Trial& t = trials_[index];
    const std::string& id = ids_[index];
    auto base_row = [&](const MethodSpec& m) {
      ResultRow row;
      row.trial_id = id;
      row.method = m.label;
      row.labels["method_name"] = m.name;
      row.labels["category"] = t.category;
      row.labels["model"] = procedural::CadModelId(t.category, t.variant);
      row.labels["group"] = t.group;
      return row;
    };
    auto failed_rows = [&](const Status& s) {
      std::vector<ResultRow> rows;
      for (const auto& m : row_methods_) {
        ResultRow row = base_row(m);
        row.status = reports::RowStatus::kFailed;
        row.message = s.message();
        rows.push_back(row);
      }
      return rows;
    };

    // ---- data: one partial view, sensor noise, added noise, at most max_points points ----
    auto model = procedural::MakeCadModel(t.category, t.variant, spec_.seed);
    if (!model.ok()) return failed_rows(model.status());
    const Pose& T_obj_cam = poses_[t.variant % poses_.size()];
    RenderOptions ro;
    ro.normals = true;  // the Kinect model needs incidence angles
    ro.mask = false;
    auto clean = context.RenderCached(model->id, *model->mesh, CameraIntrinsics::KinectV1(p_.width, p_.height),
                                      T_obj_cam, ro);
    if (!clean.ok()) return failed_rows(clean.status());
    // The data streams depend only on the instance, not on the sweep value (p14 Fig. 4 grows one network
    // from one cloud) nor on the noise level: every level sees the same Kinect noise and subset, and the
    // added noise is the same standard-normal draws scaled by its sigma (common random numbers), so a
    // curve over the levels shows the effect of the noise level, not of a new draw.
    const std::string data_id = model->id;
    RenderedView noisy = *clean;
    if (p_.noise != "none") {
      KinectNoiseParams noise;
      if (p_.noise == "gaussian") {
        noise.mode = KinectNoiseParams::Mode::kIsotropicGaussian;
        noise.gaussian_sigma_mm = p_.gaussian_sigma_mm;
      }
      auto n = ApplyKinectNoise(*clean, noise, StreamSeed(spec_.seed, data_id, "kinect_noise"));
      if (!n.ok()) return failed_rows(n.status());
      noisy = std::move(n).value();
    }
    std::vector<Eigen::Vector3f> points = UnprojectValid(noisy);
    if (points.size() > size_t(p_.max_points)) {
      // Uniform random subset (partial Fisher-Yates), kept in image order.
      Rng rng(StreamSeed(spec_.seed, data_id, "subsample"));
      std::vector<size_t> order(points.size());
      for (size_t i = 0; i < order.size(); ++i) order[i] = i;
      for (size_t i = 0; i < size_t(p_.max_points); ++i) {
        std::uniform_int_distribution<size_t> pick(i, order.size() - 1);
        std::swap(order[i], order[pick(rng)]);
      }
      order.resize(p_.max_points);
      std::sort(order.begin(), order.end());
      std::vector<Eigen::Vector3f> kept;
      for (size_t i : order) kept.push_back(points[i]);
      points = std::move(kept);
    }
    const double added_mm = p_.added_sigma_mm.empty() ? 0.0 : p_.added_sigma_mm[t.noise_index];
    if (added_mm > 0) AddIsotropicNoise(points, added_mm * 1e-3, StreamSeed(spec_.seed, data_id, "added_noise"));
    auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZRGB>>();
    Eigen::AlignedBox3f box;
    for (const auto& q : points) {
      pcl::PointXYZRGB pt;
      pt.x = q.x();
      pt.y = q.y();
      pt.z = q.z();
      pt.r = pt.g = pt.b = 128;
      cloud->push_back(pt);
      box.extend(q);
    }
    cloud->is_dense = true;
    Sample sample;
    sample.id = id;
    sample.cloud = cloud;
    sample.seed = StreamSeed(spec_.seed, id, "method");
    std::vector<Eigen::Vector3d> input_d;
    for (const auto& q : points) input_d.push_back(q.cast<double>());
    const evaluators::NearestNeighborIndex input_index(input_d);
    const double diagonal = points.empty() ? 0.0 : double(box.diagonal().norm());

    // Ground truth: the noise-free render's points are the visible true surface; the CAD mesh is
    // moved into the camera frame (the object sits at the world origin, the camera at T_obj_cam).
    std::vector<Eigen::Vector3d> visible;
    Mesh truth;
    if (p_.ground_truth) {
      for (const auto& q : UnprojectValid(*clean)) visible.push_back(q.cast<double>());
      truth = *model->mesh;
      const Eigen::Isometry3f T_cam_obj = T_obj_cam.inverse().cast<float>();
      for (auto& v : truth.vertices) v = T_cam_obj * v;
      truth.normals.clear();
    }

    std::vector<ResultRow> rows;
    for (size_t m = 0; m < p_.methods.size(); ++m) {
      const MethodSpec& spec_m = p_.methods[m];
      ResultRow row = base_row(spec_m);
      row.values["points"] = double(points.size());
      row.values["added_sigma_mm"] = added_mm;
      if (!p_.sweep_values.empty()) row.values["sweep." + p_.sweep_param] = p_.sweep_values[t.sweep_index];
      const auto t0 = Clock::now();
      const ReconstructionResult r = methods_[t.sweep_index][m]->Reconstruct(sample);
      row.timings_ms["reconstruct"] = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
      for (const auto& stage : r.times.stages) row.timings_ms["stage." + stage.stage] = stage.ms;
      if (!r.status.ok()) {
        row.status = reports::RowStatus::kFailed;
        row.message = r.status.message();
        rows.push_back(row);
        continue;
      }
      row.values["nodes"] = double(r.mesh.vertices.size());
      row.values["edges"] = double(r.edges.size());
      row.values["triangles"] = double(r.mesh.triangles.size());
      // Eq. 1 of p14 recomputed by the harness for every method: mean distance from each vertex to its
      // nearest input point (metres -> mm), and relative to the input's bounding-box diagonal.
      double eps = 0;
      for (const auto& v : r.mesh.vertices) eps += input_index.NearestDistance(v.cast<double>());
      eps = r.mesh.vertices.empty() ? 0.0 : eps / r.mesh.vertices.size();
      row.values["eps_mm"] = eps * 1e3;
      row.values["eps_rel"] = diagonal > 0 ? eps / diagonal : 0.0;
      for (const auto& [name, trace] : r.traces) {
        if (trace.empty()) continue;
        row.values[name + "_final"] = trace.back();
        for (int e : p_.trace_epochs) row.values[EpochKey(name, e)] = trace[std::min<size_t>(e, trace.size()) - 1];
        if (name == "eps_g") row.values["epochs"] = double(trace.size());
      }
      if (p_.ground_truth) {
        auto score = p14::ScoreSurface(r.mesh, truth, visible, p_.score);
        if (!score.ok()) {
          row.status = reports::RowStatus::kFailed;
          row.message = "ground truth: " + score.status().message();
          rows.push_back(row);
          continue;
        }
        row.values["accuracy_mm"] = score->accuracy_mean_m * 1e3;
        row.values["accuracy_max_mm"] = score->accuracy_max_m * 1e3;
        row.values["completeness_mm"] = score->completeness_mean_m * 1e3;
        row.values["completeness_max_mm"] = score->completeness_max_m * 1e3;
        row.values["chamfer_mm"] = score->chamfer_m * 1e3;
        row.values["hausdorff_mm"] = score->hausdorff_m * 1e3;
        row.values["coverage"] = score->coverage;
        row.values["radius_ratio"] = score->quality.mean_radius_ratio;
        row.values["min_angle_deg"] = score->quality.mean_min_angle_deg;
        row.values["skinny_fraction"] = score->quality.fraction_skinny;
      }
      if (p_.picture_methods.count(spec_m.label)) {
        auto png = Picture(context, r, points, id + "/" + spec_m.label);
        if (png.ok()) {
          row.labels["picture_png"] = p14::Base64Encode(*png);
        } else {
          row.labels["picture_png"] = "";
          row.message = "picture: " + png.status().message();
        }
      }
      rows.push_back(row);
    }
    if (p_.score_input) {
      // The noisy input points scored as a vertex-only "reconstruction": what no denoising gives.
      ResultRow row = base_row(MethodSpec{"-", kInputLabel, {}});
      row.values["points"] = double(points.size());
      row.values["added_sigma_mm"] = added_mm;
      if (!p_.sweep_values.empty()) row.values["sweep." + p_.sweep_param] = p_.sweep_values[t.sweep_index];
      row.values["nodes"] = double(points.size());
      Mesh input_mesh;
      input_mesh.vertices = points;
      auto score = p14::ScoreSurface(input_mesh, truth, visible, p_.score);
      if (!score.ok()) {
        row.status = reports::RowStatus::kFailed;
        row.message = "ground truth: " + score.status().message();
      } else {
        row.values["accuracy_mm"] = score->accuracy_mean_m * 1e3;
        row.values["accuracy_max_mm"] = score->accuracy_max_m * 1e3;
        row.values["completeness_mm"] = score->completeness_mean_m * 1e3;
        row.values["completeness_max_mm"] = score->completeness_max_m * 1e3;
        row.values["chamfer_mm"] = score->chamfer_m * 1e3;
        row.values["hausdorff_mm"] = score->hausdorff_m * 1e3;
        row.values["coverage"] = score->coverage;
      }
      rows.push_back(row);
    }
    return rows;
  }

  Status Aggregate(const std::vector<ResultRow>& rows, reports::ExperimentReport* report) const override {
    // Rows by method label and group, in plan order.
    std::map<std::string, std::map<std::string, std::vector<const ResultRow*>>> ok;
    std::map<std::string, int> failed;
    for (const auto& r : rows) {
      if (r.status == reports::RowStatus::kOk) {
        ok[r.method][r.labels.count("group") ? r.labels.at("group") : ""].push_back(&r);
      } else {
        ++failed[r.method];
      }
    }
    auto mean_of = [](const std::vector<const ResultRow*>& rs, const std::string& key, double* mean, double* sd,
                      size_t* n) {
      double s = 0, s2 = 0;
      size_t k = 0;
      for (const ResultRow* r : rs) {
        auto it = r->values.find(key);
        if (it == r->values.end()) continue;
        s += it->second;
        s2 += it->second * it->second;
        ++k;
      }
      if (n) *n = k;
      if (k == 0) return false;
      *mean = s / k;
      if (sd) *sd = k > 1 ? std::sqrt(std::max(0.0, (s2 - s * s / k) / (k - 1))) : 0.0;
      return true;
    };
    struct Key {
      const char* value;
      Direction direction;
    };
    static const Key kKeys[] = {
        {"eps_g_final", Direction::kLowerIsBetter}, {"eps_mm", Direction::kLowerIsBetter},
        {"eps_rel", Direction::kLowerIsBetter},     {"epochs", Direction::kLowerIsBetter},
        {"nodes", Direction::kHigherIsBetter},      {"edges", Direction::kHigherIsBetter},
        {"triangles", Direction::kHigherIsBetter},  {"points", Direction::kHigherIsBetter},
        {"accuracy_mm", Direction::kLowerIsBetter}, {"completeness_mm", Direction::kLowerIsBetter},
        {"chamfer_mm", Direction::kLowerIsBetter},  {"hausdorff_mm", Direction::kLowerIsBetter},
        {"coverage", Direction::kHigherIsBetter},   {"radius_ratio", Direction::kHigherIsBetter},
        {"min_angle_deg", Direction::kHigherIsBetter}, {"skinny_fraction", Direction::kLowerIsBetter},
    };
    auto add_metric = [&](const std::string& name, double value, Direction d) {
      reports::Metric m;
      m.name = name;
      m.value = value;
      m.direction = d;
      report->metrics.push_back(std::move(m));
    };

    // ---- headline metrics per (group, method) and the per-method table ----
    reports::Table summary{"summary", "Means per method and group (ok rows)", {"method", "group", "rows_ok", "rows_failed"}, {}};
    for (const Key& k : kKeys) summary.columns.push_back(k.value);
    summary.columns.push_back("reconstruct_ms_mean");
    for (const auto& m : row_methods_) {
      for (const std::string& g : groups_) {
        auto it = ok[m.label].find(g);
        const std::vector<const ResultRow*> empty;
        const auto& rs = it == ok[m.label].end() ? empty : it->second;
        std::vector<std::string> line{m.label, g.empty() ? "all" : g, std::to_string(rs.size()),
                                      std::to_string(failed[m.label])};
        for (const Key& k : kKeys) {
          double mean = 0;
          if (mean_of(rs, k.value, &mean, nullptr, nullptr)) {
            add_metric(std::string(k.value) + "/" + (g.empty() ? "" : g + "/") + m.label, mean, k.direction);
            line.push_back(Fixed(mean, 4));
          } else {
            line.push_back("");
          }
        }
        double ms = 0;
        size_t n = 0;
        for (const ResultRow* r : rs) {
          if (auto t = r->timings_ms.find("reconstruct"); t != r->timings_ms.end()) {
            ms += t->second;
            ++n;
          }
        }
        line.push_back(n ? Fixed(ms / n, 2) : "");
        summary.rows.push_back(std::move(line));
      }
      // Run time over every ok row of the method (p14: "average response time about 115 ms").
      std::vector<double> times;
      for (const auto& [g, rs] : ok[m.label]) {
        for (const ResultRow* r : rs) {
          if (auto t = r->timings_ms.find("reconstruct"); t != r->timings_ms.end()) times.push_back(t->second);
        }
      }
      if (!times.empty()) {
        reports::Metric t;
        t.name = "reconstruct_ms_mean/" + m.label;
        double s = 0;
        for (double x : times) s += x;
        t.value = s / times.size();
        t.direction = Direction::kLowerIsBetter;
        t.is_timing = true;
        t.repeats = times;
        report->metrics.push_back(t);
      }
    }
    report->tables.push_back(std::move(summary));

    // ---- traces at the recorded epochs: mean and std per category (p14 Fig. 3) ----
    std::set<std::string> trace_names;
    for (const auto& r : rows) {
      for (const auto& [key, v] : r.values) {
        const auto at = key.find("@e");
        if (at != std::string::npos) trace_names.insert(key.substr(0, at));
      }
    }
    for (const std::string& trace : trace_names) {
      for (const auto& m : row_methods_) {
        for (const std::string& g : groups_) {
          auto it = ok[m.label].find(g);
          if (it == ok[m.label].end()) continue;
          const std::string suffix = (g.empty() ? "" : "/" + g) + "/" + m.label;
          reports::LineChartFigure mean_fig, sd_fig;
          mean_fig.id = "trace_mean_" + trace + "_" + m.label + (g.empty() ? "" : "_" + Slug(g));
          mean_fig.title = trace + " mean over instances vs epoch, " + m.label + (g.empty() ? "" : ", " + g);
          mean_fig.x_label = "epoch";
          mean_fig.y_label = trace + " (method units; eps_g: metres)";
          sd_fig = mean_fig;
          sd_fig.id = "trace_std_" + mean_fig.id.substr(11);
          sd_fig.title = trace + " standard deviation over instances vs epoch, " + m.label + (g.empty() ? "" : ", " + g);
          reports::Table table{"trace_" + trace + "_" + m.label + (g.empty() ? "" : "_" + Slug(g)),
                               trace + " mean (std) per category at the recorded epochs, " + m.label,
                               {"category"}, {}};
          for (int e : p_.trace_epochs) table.columns.push_back("epoch_" + std::to_string(e));
          std::vector<std::string> cats = p_.categories;
          cats.push_back("all");
          for (const std::string& c : cats) {
            std::vector<const ResultRow*> rs;
            for (const ResultRow* r : it->second) {
              if (c == "all" || r->labels.at("category") == c) rs.push_back(r);
            }
            reports::LineSeries ms{c, {}, {}}, ss{c, {}, {}};
            std::vector<std::string> line{c};
            for (int e : p_.trace_epochs) {
              double mean = 0, sd = 0;
              if (mean_of(rs, EpochKey(trace, e), &mean, &sd, nullptr)) {
                ms.x.push_back(e);
                ms.y.push_back(mean);
                ss.x.push_back(e);
                ss.y.push_back(sd);
                line.push_back(Fixed(mean, 5) + " (" + Fixed(sd, 5) + ")");
                if (c == "all") {
                  add_metric(EpochKey(trace, e) + suffix, mean, Direction::kLowerIsBetter);
                  add_metric(EpochKey(trace, e) + "_std" + suffix, sd, Direction::kLowerIsBetter);
                }
              } else {
                line.push_back("");
              }
            }
            if (!ms.x.empty()) {
              mean_fig.series.push_back(ms);
              sd_fig.series.push_back(ss);
            }
            table.rows.push_back(std::move(line));
          }
          if (!mean_fig.series.empty()) {
            report->line_charts.push_back(std::move(mean_fig));
            report->line_charts.push_back(std::move(sd_fig));
            report->tables.push_back(std::move(table));
          }
        }
      }
    }

    // ---- the swept method param (p14 Fig. 4: epochs) ----
    if (!p_.sweep_values.empty()) {
      static const char* kSweepKeys[] = {"eps_g_final", "eps_mm", "nodes", "edges", "triangles", "chamfer_mm"};
      for (const char* key : kSweepKeys) {
        reports::LineChartFigure fig;
        fig.id = std::string("sweep_") + key;
        fig.title = std::string(key) + " vs " + p_.sweep_param + " (mean over instances)";
        fig.x_label = p_.sweep_param;
        fig.y_label = key;
        for (const auto& m : row_methods_) {
          reports::LineSeries s{m.label, {}, {}};
          for (const auto& [g, rs] : ok[m.label]) {
            double mean = 0;
            if (!mean_of(rs, key, &mean, nullptr, nullptr)) continue;
            s.x.push_back(rs.front()->values.at("sweep." + p_.sweep_param));
            s.y.push_back(mean);
          }
          SortSeries(&s);
          if (!s.x.empty()) fig.series.push_back(s);
        }
        if (std::string(key) == "eps_g_final" && !p_.published_x.empty()) {
          fig.published.push_back({p_.published_curve_name.empty() ? "paper" : p_.published_curve_name,
                                   p_.published_x, p_.published_y});
        }
        if (!fig.series.empty()) report->line_charts.push_back(std::move(fig));
      }
    }

    // ---- the noise level (beyond the paper: ground truth vs noise) ----
    if (p_.added_sigma_mm.size() > 1) {
      static const char* kNoiseKeys[] = {"chamfer_mm", "hausdorff_mm", "accuracy_mm", "completeness_mm",
                                         "coverage", "triangles", "radius_ratio", "eps_mm"};
      for (const char* key : kNoiseKeys) {
        reports::LineChartFigure fig;
        fig.id = std::string("noise_") + key;
        fig.title = std::string(key) + " vs added isotropic noise on top of the sensor model (mean over instances)";
        fig.x_label = "added sigma (mm)";
        fig.y_label = key;
        for (const auto& m : row_methods_) {
          reports::LineSeries s{m.label, {}, {}};
          for (const auto& [g, rs] : ok[m.label]) {
            double mean = 0;
            if (!mean_of(rs, key, &mean, nullptr, nullptr)) continue;
            s.x.push_back(rs.front()->values.at("added_sigma_mm"));
            s.y.push_back(mean);
          }
          SortSeries(&s);
          if (!s.x.empty()) fig.series.push_back(s);
        }
        if (!fig.series.empty()) report->line_charts.push_back(std::move(fig));
      }
    }

    // ---- pictures ----
    for (const auto& r : rows) {
      auto it = r.labels.find("picture_png");
      if (it == r.labels.end() || it->second.empty()) continue;
      reports::ImageFigure img;
      img.id = "picture_" + Slug(r.trial_id + "_" + r.method);
      img.title = r.trial_id + ", " + r.method;
      auto v = [&](const char* k) { return r.values.count(k) ? G(r.values.at(k)) : std::string("-"); };
      img.caption = "nodes " + v("nodes") + ", edges " + v("edges") + ", triangles " + v("triangles") +
                    ", eps_g (method) " + v("eps_g_final") + " m, eps (harness) " + v("eps_mm") + " mm" +
                    (r.values.count("chamfer_mm") ? ", Chamfer to the true surface " + v("chamfer_mm") + " mm" : "") +
                    ". Spheres: vertices sized and coloured (viridis) by the per-vertex value (p14: mean APSP "
                    "length); dark lines: edges; light surface: triangles; grey dots: input points.";
      img.png_base64 = it->second;
      report->images.push_back(std::move(img));
    }
    return Status::Ok();
  }

 private:
  struct Trial {
    std::string category;
    int variant;
    size_t noise_index, sweep_index;
    std::string group;
  };

  static std::string Slug(const std::string& s) {
    std::string out;
    for (char c : s) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '_') ? c : '_';
    return out;
  }
  static void SortSeries(reports::LineSeries* s) {
    std::vector<std::pair<double, double>> xy;
    for (size_t i = 0; i < s->x.size(); ++i) xy.emplace_back(s->x[i], s->y[i]);
    std::sort(xy.begin(), xy.end());
    for (size_t i = 0; i < xy.size(); ++i) std::tie(s->x[i], s->y[i]) = xy[i];
  }

  Result<std::string> Picture(WorkerContext& context, const ReconstructionResult& r,
                              const std::vector<Eigen::Vector3f>& points, const std::string& key) const {
    PB_ASSIGN_OR_RETURN(Renderer * renderer, context.GetRenderer());
    const Mesh scene = p14::MakeNetworkPictureMesh(r, p_.picture_points ? points : std::vector<Eigen::Vector3f>{},
                                                   p_.picture);
    PB_ASSIGN_OR_RETURN(MeshHandle handle, context.UploadOnce("p14_picture/" + key, scene));
    return p14::RenderPicturePng(*renderer, handle, scene, p_.picture);
  }

  ExperimentSpec spec_;
  Params p_;
  Registries registries_;
  std::vector<Pose> poses_;
  std::vector<MethodSpec> row_methods_;  // p_.methods (+ the input_points row)
  std::vector<std::vector<std::unique_ptr<SurfaceReconstructor>>> methods_;  // [sweep][method]
  std::vector<Trial> trials_;
  std::vector<std::string> ids_;
  std::vector<std::string> groups_;  // distinct groups in plan order
};

}  // namespace

Result<std::unique_ptr<PlannedExperiment>> PlanSurfaceReconstruction(const ExperimentSpec& spec) {
  Registries registries;
  RegisterBuiltinMethods(registries);
  Params params;
  PB_RETURN_IF_ERROR(ReadParams(spec, registries, &params));
  return std::unique_ptr<PlannedExperiment>(new SurfaceReconstruction(spec, std::move(params)));
}

}  // namespace perceptbench::experiments
