// The p14 GNG drivers (epoch loops, stopping rules, input-side queries with pcl::KdTreeFLANN, PCL's
// surface variation for the refinement set) and the two registered reconstructors.
#include "methods/p14_gng/p14_gng.h"

#include <pcl/features/normal_3d.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/search/kdtree.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <nlohmann/json.hpp>
#include <numeric>
#include <random>

#include "datasets/core/check.h"
#include "datasets/core/rng.h"
#include "methods/api/input_check.h"
#include "datasets/core/params_codec.h"
#include "methods/p14_gng/graph_tools.h"

namespace perceptbench::p14 {
namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

Status ValidateFritzkeConstants(double eps_b, double eps_n, int a_max, double alpha, double d) {
  PB_RETURN_IF_ERROR(params::RequireInRange("eps_b", eps_b, 1e-9, 1.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("eps_n", eps_n, 0.0, eps_b));
  PB_RETURN_IF_ERROR(params::RequireAtLeast("a_max", a_max, 1));
  PB_RETURN_IF_ERROR(params::RequireInRange("alpha", alpha, 1e-9, 1.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("d", d, 1e-9, 1.0));
  return Status::Ok();
}

/// The original points and the queries Algorithm 2 makes on them.
class InputIndex {
 public:
  explicit InputIndex(const std::vector<Eigen::Vector3f>& points) : cloud_(new Cloud) {
    cloud_->reserve(points.size());
    for (const auto& p : points) cloud_->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
    tree_.setInputCloud(cloud_);
  }
  /// Distance from q to the nearest original point, metres.
  float NearestDistance(const Eigen::Vector3f& q) const {
    pcl::PointXYZ p(q.x(), q.y(), q.z());
    std::vector<int> idx(1);
    std::vector<float> d2(1);
    if (tree_.nearestKSearch(p, 1, idx, d2) < 1) return std::numeric_limits<float>::infinity();
    return std::sqrt(d2[0]);
  }
  /// h: mean distance of each point to its nearest other point, metres.
  double MeanSpacing() const {
    double sum = 0.0;
    std::vector<int> idx(2);
    std::vector<float> d2(2);
    for (size_t i = 0; i < cloud_->size(); ++i) {
      if (tree_.nearestKSearch(static_cast<int>(i), 2, idx, d2) == 2) sum += std::sqrt(d2[1]);
    }
    return sum / static_cast<double>(cloud_->size());
  }
  /// Indices of the points whose surface variation over k neighbours exceeds `threshold`.
  std::vector<int> HighCurvature(int k, double threshold) const {
    pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
    ne.setInputCloud(cloud_);
    ne.setSearchMethod(pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
    ne.setKSearch(std::min<int>(k, static_cast<int>(cloud_->size())));
    pcl::PointCloud<pcl::Normal> normals;
    ne.compute(normals);
    std::vector<int> out;
    for (size_t i = 0; i < normals.size(); ++i) {
      const float c = normals[i].curvature;
      if (std::isfinite(c) && c > threshold) out.push_back(static_cast<int>(i));
    }
    return out;
  }
  /// eps(G), Eq. 1: mean over neurons of the distance to the nearest original point.
  double MeanNeuronDistance(const GrowingNeuralGas& gng) const {
    double sum = 0.0;
    int n = 0;
    for (int id = 0; id < gng.IdLimit(); ++id) {
      if (!gng.Alive(id)) continue;
      sum += NearestDistance(gng.Position(id));
      ++n;
    }
    return n > 0 ? sum / n : 0.0;
  }

 private:
  Cloud::Ptr cloud_;
  pcl::KdTreeFLANN<pcl::PointXYZ> tree_;
};

struct Prepared {
  double spacing_m = 0.0;
  Eigen::AlignedBox3f bounds;
};

Result<Prepared> Prepare(const std::vector<Eigen::Vector3f>& points, int min_points, const InputIndex& index,
                         double noise_sigma_m_per_h, const char* name) {
  if (static_cast<int>(points.size()) < std::max(min_points, 3)) {
    return InvalidInput(std::string(name) + ": empty_input: " + std::to_string(points.size()) +
                        " points, need at least " + std::to_string(std::max(min_points, 3)));
  }
  Prepared p;
  p.spacing_m = index.MeanSpacing();
  if (!(p.spacing_m > 0.0) || !std::isfinite(p.spacing_m)) {
    return InvalidInput(std::string(name) + ": degenerate input: all points coincide (mean spacing 0)");
  }
  for (const auto& q : points) p.bounds.extend(q);
  // Margin: neurons move towards (noisy) signals, so they stay within the signals' hull.
  const float margin = static_cast<float>(p.spacing_m * (1.0 + 8.0 * noise_sigma_m_per_h));
  p.bounds.min().array() -= margin;
  p.bounds.max().array() += margin;
  return p;
}

void Record(const GrowingNeuralGas& gng, const InputIndex& index, GngRun* run) {
  run->eps_history_m.push_back(index.MeanNeuronDistance(gng));
  run->num_nodes_history.push_back(gng.NumNeurons());
  run->num_edges_history.push_back(gng.NumEdges());
}

void InitTwo(const std::vector<Eigen::Vector3f>& points, Rng& rng, GrowingNeuralGas* gng) {
  // Alg. 2 steps 2-4: two distinct random points of P, connected.
  std::uniform_int_distribution<int> pick(0, static_cast<int>(points.size()) - 1);
  const int i = pick(rng);
  int j = pick(rng);
  for (int tries = 0; j == i && tries < 64; ++tries) j = pick(rng);
  if (j == i) j = (i + 1) % static_cast<int>(points.size());
  const int a = gng->AddNeuron(points[i]);
  const int b = gng->AddNeuron(points[j]);
  gng->Connect(a, b);
}

void Finish(GrowingNeuralGas& gng, GngRun* run) {
  gng.Export(&run->neurons, &run->edges);
  {
    ScopedStageTimer t(&run->times, "triangles");
    run->triangles = CliqueTriangles(static_cast<int>(run->neurons.size()), run->edges);
    OrientTowards(run->neurons, Eigen::Vector3f::Zero(), &run->triangles);
  }
  ScopedStageTimer t(&run->times, "apsp");
  run->mean_shortest_path_m = MeanShortestPathLengths(run->neurons, run->edges);
}

std::vector<Eigen::Vector3f> FinitePoints(const pcl::PointCloud<pcl::PointXYZRGB>& cloud) {
  std::vector<Eigen::Vector3f> points;
  points.reserve(cloud.size());
  for (const auto& p : cloud) points.emplace_back(p.x, p.y, p.z);
  return points;
}

template <class P, class RunFn>
ReconstructionResult ReconstructSample(const Sample& sample, const char* name, const P& params, RunFn run_fn) {
  ReconstructionResult result;
  const std::string context = std::string(name) + ": sample \"" + sample.id + "\"";
  std::vector<Eigen::Vector3f> points;
  {
    ScopedStageTimer t(&result.times, "sanitize");
    Result<pcl::PointCloud<pcl::PointXYZRGB>::Ptr> cloud =
        FiniteCloudCopy(sample, name, static_cast<size_t>(std::max(params.min_points, 3)));
    if (!cloud.ok()) {
      result.status = cloud.status();
      return result;
    }
    points = FinitePoints(*cloud.value());
  }
  try {
    Result<GngRun> run = run_fn(points, params, sample.seed);
    if (!run.ok()) {
      result.status = run.status().WithContext(context);
      return result;
    }
    StageTimes sanitize = result.times;
    result = ToReconstructionResult(std::move(run).value());
    sanitize.Merge(result.times);
    result.times = sanitize;
  } catch (const std::exception& e) {
    result = ReconstructionResult();
    result.status = InternalError(context + ": threw: " + e.what());
  }
  return result;
}

// Both algorithms' input check: fewer than max(min_points, 3) points is kInvalidInput "empty_input"
// (the conformance suite's contract for an unusable cloud).
Status CheckEnoughPoints(size_t num_points, int min_points, const char* method) {
  const int need = std::max(min_points, 3);
  if (static_cast<int>(num_points) >= need) return Status::Ok();
  return InvalidInput(std::string(method) + ": empty_input: " + std::to_string(num_points) +
                      " points, need at least " + std::to_string(need));
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Params

Status FritzkeGngParams::Validate() const {
  PB_RETURN_IF_ERROR(ValidateFritzkeConstants(eps_b, eps_n, a_max, alpha, d));
  PB_RETURN_IF_ERROR(params::RequireAtLeast("lambda", lambda, 1));
  PB_RETURN_IF_ERROR(params::RequireInRange("max_neurons", max_neurons, 2, 1e6));
  PB_RETURN_IF_ERROR(params::RequireInRange("max_epochs", max_epochs, 1, 1e6));
  PB_RETURN_IF_ERROR(params::RequireAtLeast("min_points", min_points, 3));
  return Status::Ok();
}

GngConfig FritzkeGngParams::Config() const {
  GngConfig c;
  c.eps_b = eps_b;
  c.eps_n = eps_n;
  c.a_max = a_max;
  c.alpha = alpha;
  c.d = d;
  c.error_measure = error_measure;
  c.max_neurons = max_neurons;
  return c;
}

Status ModifiedGngParams::Validate() const {
  PB_RETURN_IF_ERROR(ValidateFritzkeConstants(eps_b, eps_n, a_max, alpha, d));
  PB_RETURN_IF_ERROR(params::RequireGreater("t_gamma_spacing", t_gamma_spacing, 0.0));
  PB_RETURN_IF_ERROR(params::RequireGreater("t_beta_spacing", t_beta_spacing, 0.0));
  PB_RETURN_IF_ERROR(params::RequireAtLeast("t_alpha_spacing", t_alpha_spacing, 0.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("max_epochs", max_epochs, 1, 1e6));
  PB_RETURN_IF_ERROR(params::RequireInRange("min_epochs", min_epochs, 1, max_epochs));
  PB_RETURN_IF_ERROR(params::RequireInRange("max_neurons", max_neurons, 2, 1e6));
  PB_RETURN_IF_ERROR(params::RequireInRange("noise_sigma_spacing", noise_sigma_spacing, 0.0, 100.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("curvature_k", curvature_k, 3, 1000));
  PB_RETURN_IF_ERROR(params::RequireInRange("curvature_threshold", curvature_threshold, 0.0, 1.0));
  PB_RETURN_IF_ERROR(params::RequireAtLeast("min_points", min_points, 3));
  return Status::Ok();
}

GngConfig ModifiedGngParams::Config() const {
  GngConfig c;
  c.eps_b = eps_b;
  c.eps_n = eps_n;
  c.a_max = a_max;
  c.alpha = alpha;
  c.d = d;
  c.error_measure = error_measure;
  c.max_neurons = max_neurons;
  return c;
}

// ---------------------------------------------------------------------------------------------
// Algorithm 2

Result<GngRun> RunModifiedGng(const std::vector<Eigen::Vector3f>& points, const ModifiedGngParams& params,
                              uint64_t seed) {
  PB_CHECK(params.Validate().ok()) << params.Validate().message();
  static constexpr const char* kRunName = ModifiedGngReconstructor::kName;
  GngRun run;
  run.num_input_points = static_cast<int>(points.size());
  PB_RETURN_IF_ERROR(CheckEnoughPoints(points.size(), params.min_points, kRunName));
  // Step 1: buffer P in P_ori (`points`; the index answers every query against it).
  ScopedStageTimer prep_timer(&run.times, "preprocess");
  const InputIndex index(points);
  PB_ASSIGN_OR_RETURN(const Prepared prep,
                      Prepare(points, params.min_points, index,
                              params.noise_each_epoch ? params.noise_sigma_spacing : 0.0, kRunName));
  const double h = prep.spacing_m;
  run.spacing_m = h;
  const std::vector<int> refine_set =
      params.refine ? index.HighCurvature(params.curvature_k, params.curvature_threshold) : std::vector<int>{};
  run.num_refine_points = static_cast<int>(refine_set.size());
  prep_timer.Stop();

  ScopedStageTimer gng_timer(&run.times, "gng");
  const double area_hint = static_cast<double>(points.size()) * h * h;
  GrowingNeuralGas gng(params.Config(), prep.bounds, area_hint);
  Rng init_rng(StreamSeed(seed, kRunName, "init"));
  Rng signal_rng(StreamSeed(seed, kRunName, "signals"));
  Rng noise_rng(StreamSeed(seed, kRunName, "noise"));
  InitTwo(points, init_rng, &gng);

  const double t_gamma = params.t_gamma_spacing * (params.error_measure == ErrorMeasure::kDistance ? h : h * h);
  const float t_beta = static_cast<float>(params.t_beta_spacing * h);
  const double t_alpha = params.t_alpha_spacing * h;
  const float sigma = static_cast<float>(params.noise_sigma_spacing * h);

  std::vector<Eigen::Vector3f> current = points;  // P of the running epoch
  std::vector<int> order(points.size());
  std::vector<int> refine_order = refine_set;
  auto fire = [&](const Eigen::Vector3f& p) {  // steps 5-13 for one signal
    gng.Adapt(p);
    if (gng.MaxError() > t_gamma) gng.InsertAtMaxError();
    gng.DecayErrors();
    ++run.signals;
  };
  auto consistency_check = [&] {  // step 15
    gng.RemoveNeuronsIf([&](const Eigen::Vector3f& w) { return index.NearestDistance(w) > t_beta; });
    if (gng.NumNeurons() < 2) {
      // Everything was removed (not covered by the paper): restart from two random points.
      std::vector<int> ids;
      gng.Export(nullptr, nullptr, &ids);
      for (const int id : ids) gng.RemoveNeuron(id, false);
      InitTwo(points, init_rng, &gng);
    }
  };
  for (int epoch = 1; epoch <= params.max_epochs; ++epoch) {
    // Steps 5-14: the whole (noisy) set once, in a fresh random order.
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), signal_rng);
    for (const int i : order) fire(current[i]);
    consistency_check();
    // Step 16: refinement, the high-curvature points once more (then the consistency check).
    if (!refine_order.empty()) {
      std::shuffle(refine_order.begin(), refine_order.end(), signal_rng);
      for (const int i : refine_order) fire(current[i]);
      consistency_check();
    }
    // Step 17: P = P_ori + Gaussian noise for the next epoch.
    if (params.noise_each_epoch && sigma > 0.0f) {
      std::normal_distribution<float> noise(0.0f, sigma);
      for (size_t i = 0; i < points.size(); ++i) {
        current[i] = points[i] + Eigen::Vector3f(noise(noise_rng), noise(noise_rng), noise(noise_rng));
      }
    }
    // Step 18: eps(G) (Eq. 1) against P_ori.
    Record(gng, index, &run);
    run.epochs = epoch;
    if (epoch >= params.min_epochs && run.eps_history_m.back() < t_alpha) {
      run.reached_t_alpha = true;
      break;
    }
  }
  gng_timer.Stop();
  Finish(gng, &run);
  return run;
}

// ---------------------------------------------------------------------------------------------
// Algorithm 1

Result<GngRun> RunFritzkeGng(const std::vector<Eigen::Vector3f>& points, const FritzkeGngParams& params,
                             uint64_t seed) {
  PB_CHECK(params.Validate().ok()) << params.Validate().message();
  static constexpr const char* kRunName = FritzkeGngReconstructor::kName;
  GngRun run;
  run.num_input_points = static_cast<int>(points.size());
  PB_RETURN_IF_ERROR(CheckEnoughPoints(points.size(), params.min_points, kRunName));
  ScopedStageTimer prep_timer(&run.times, "preprocess");
  const InputIndex index(points);
  PB_ASSIGN_OR_RETURN(const Prepared prep, Prepare(points, params.min_points, index, 0.0, kRunName));
  run.spacing_m = prep.spacing_m;
  prep_timer.Stop();

  ScopedStageTimer gng_timer(&run.times, "gng");
  GrowingNeuralGas gng(params.Config(), prep.bounds,
                       static_cast<double>(points.size()) * prep.spacing_m * prep.spacing_m);
  Rng init_rng(StreamSeed(seed, kRunName, "init"));
  Rng signal_rng(StreamSeed(seed, kRunName, "signals"));
  InitTwo(points, init_rng, &gng);
  std::uniform_int_distribution<int> pick(0, static_cast<int>(points.size()) - 1);
  const long long per_epoch = static_cast<long long>(points.size());
  const long long max_signals = per_epoch * params.max_epochs;
  bool full = false;
  for (long long t = 1; t <= max_signals && !full; ++t) {
    gng.Adapt(points[pick(signal_rng)]);          // steps 4-10
    if (t % params.lambda == 0) {                 // step 11
      gng.InsertAtMaxError();
      full = gng.NumNeurons() >= params.max_neurons;  // step 13's criterion
    }
    gng.DecayErrors();  // step 12
    run.signals = t;
    if (t % per_epoch == 0) {
      Record(gng, index, &run);
      run.epochs = static_cast<int>(t / per_epoch);
    } else if (full) {
      Record(gng, index, &run);  // the final partial epoch
      run.epochs = static_cast<int>(t / per_epoch) + 1;
    }
  }
  gng_timer.Stop();
  Finish(gng, &run);
  return run;
}

// ---------------------------------------------------------------------------------------------
// Reconstructors

ReconstructionResult ToReconstructionResult(GngRun run) {
  ReconstructionResult r;
  r.mesh.vertices = std::move(run.neurons);
  r.mesh.triangles = std::move(run.triangles);
  r.edges = std::move(run.edges);
  r.vertex_values = std::move(run.mean_shortest_path_m);
  r.traces["eps_g"] = run.eps_history_m;
  r.traces["num_nodes"].assign(run.num_nodes_history.begin(), run.num_nodes_history.end());
  r.traces["num_edges"].assign(run.num_edges_history.begin(), run.num_edges_history.end());
  r.times = run.times;
  return r;
}

Result<std::unique_ptr<SurfaceReconstructor>> FritzkeGngReconstructor::Create(const nlohmann::json& j) {
  return params::CreateMethod<SurfaceReconstructor, FritzkeGngReconstructor, FritzkeGngParams>(j);
}

FritzkeGngReconstructor::FritzkeGngReconstructor(const FritzkeGngParams& params) : params_(params) {
  PB_CHECK(params_.Validate().ok()) << params_.Validate().message();
}

nlohmann::json FritzkeGngReconstructor::ParamsJson() const { return params::ToJson(params_); }

ReconstructionResult FritzkeGngReconstructor::Reconstruct(const Sample& sample) const {
  return ReconstructSample(sample, kName, params_, &RunFritzkeGng);
}

Result<std::unique_ptr<SurfaceReconstructor>> ModifiedGngReconstructor::Create(const nlohmann::json& j) {
  return params::CreateMethod<SurfaceReconstructor, ModifiedGngReconstructor, ModifiedGngParams>(j);
}

ModifiedGngReconstructor::ModifiedGngReconstructor(const ModifiedGngParams& params) : params_(params) {
  PB_CHECK(params_.Validate().ok()) << params_.Validate().message();
}

nlohmann::json ModifiedGngReconstructor::ParamsJson() const { return params::ToJson(params_); }

ReconstructionResult ModifiedGngReconstructor::Reconstruct(const Sample& sample) const {
  return ReconstructSample(sample, kName, params_, &RunModifiedGng);
}

}  // namespace perceptbench::p14
