// Paper p14 (Mueller, Hochgeschwender, Ploeger 2011, "Surface reconstruction with Growing Neural
// Gas"): Fritzke's GNG (Algorithm 1) as `p14_gng_fritzke` and the paper's modified GNG (Algorithm 2)
// as `p14_gng_modified`, both SurfaceReconstructors. The network is grown on the finite points of
// the view (sensor frame, metres); the result's mesh vertices are the neurons, its edges the graph,
// its triangles the graph's 3-cliques (oriented towards the sensor origin), vertex_values each
// neuron's mean all-pairs-shortest-path length (metres) and traces the per-epoch series
//   "eps_g"     eps(G) of Eq. 1: mean distance neuron -> nearest ORIGINAL input point, metres,
//   "num_nodes", "num_edges"  network size after the epoch.
// The free functions RunModifiedGng / RunFritzkeGng give the same run with more detail (GngRun).
//
// Scale: the thresholds of Algorithm 2 (t_gamma, t_beta, t_alpha) and the noise of step 17 are
// given in units of the input's sample spacing h = mean nearest-neighbour distance of the view's
// points (metres, measured per cloud), because the paper gives neither values nor units and the
// views differ in size and density; GngRun::spacing_m reports h.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "datasets/core/status.h"
#include "methods/api/stage_times.h"
#include "methods/api/surface_reconstructor.h"
#include "methods/p14_gng/growing_neural_gas.h"

namespace perceptbench::p14 {

inline std::array<std::pair<ErrorMeasure, const char*>, 2> EnumNames(ErrorMeasure) {
  return {{{ErrorMeasure::kSquaredDistance, "squared_distance"}, {ErrorMeasure::kDistance, "distance"}}};
}

/// Algorithm 1 (Fritzke 1995 as p14 states it). Defaults: Fritzke 1995's published constants.
struct FritzkeGngParams {
  double eps_b = 0.2;    // winner step fraction, (0, 1] (Fritzke 1995)
  double eps_n = 0.006;  // neighbour step fraction, [0, eps_b] (Fritzke 1995)
  int a_max = 50;        // max edge age, signals (Fritzke 1995)
  double alpha = 0.5;    // error factor of q and f at an insertion, (0, 1] (Fritzke 1995)
  double d = 0.995;      // error decay per signal, (0, 1] (Fritzke 1995)
  int lambda = 100;      // signals between insertions (Fritzke 1995; Alg. 1 step 11)
  ErrorMeasure error_measure = ErrorMeasure::kSquaredDistance;  // Fritzke 1995: squared distance
  // Stopping (Alg. 1 step 13 "e.g. G has reached max. number of neurons"; not given by p14):
  int max_neurons = 100;  // a choice: the size of the paper's Fig. 5 networks (97-107 neurons)
  int max_epochs = 100;   // cap, in epochs of |P| signals (the paper's longest run is 100 epochs)
  int min_points = 20;    // fewer finite points fail the sample (a choice); >= 3

  Status Validate() const;
  GngConfig Config() const;

  template <class F>
  void VisitFields(F&& f) {
    f("eps_b", eps_b);
    f("eps_n", eps_n);
    f("a_max", a_max);
    f("alpha", alpha);
    f("d", d);
    f("lambda", lambda);
    f("error_measure", error_measure);
    f("max_neurons", max_neurons);
    f("max_epochs", max_epochs);
    f("min_points", min_points);
  }
};

/// Algorithm 2 (the paper's modified GNG). eps_b ... d: Fritzke 1995. Everything else is not given
/// by the paper; each default says why it was chosen. h = the view's mean nearest-neighbour spacing.
struct ModifiedGngParams {
  double eps_b = 0.2;    // (Fritzke 1995)
  double eps_n = 0.006;  // (Fritzke 1995)
  int a_max = 50;        // (Fritzke 1995)
  double alpha = 0.5;    // (Fritzke 1995)
  double d = 0.995;      // (Fritzke 1995)
  // p14 Alg. 2 step 8 says "Add distance between n1 and p to error counter" with the norm of Eq. 2.
  ErrorMeasure error_measure = ErrorMeasure::kDistance;
  // t_gamma (step 12), units of h (of h^2 with squared_distance): insert when the largest error
  // exceeds it. Because step 12 may insert after every signal, the size is set in the first epoch
  // (errors are large while the net is small) and then hardly changes; so t_gamma picks the
  // resolution. 10 h: calibrated on synthetic 1000-point spheres/planes (tests/bench, not the
  // experiment data) to about one neuron per 8-10 input points (103 on a 1024-point plane, 109 on a
  // full sphere, 130 on a half sphere), a compact mesh with ~1.5 cm neuron spacing on a 0.8 m view.
  // Note: that is about the size of the paper's Fig. 5 networks (97-107), so node counts compared
  // with Fig. 5 are not an independent check. (2.4 h, the steady-state estimate, overshoots to
  // ~600-800 neurons.)
  double t_gamma_spacing = 10.0;
  // t_beta (step 15), units of h: neurons farther from every original point are removed. 3 h: well
  // off the sampled surface (a neuron on it is within ~0.7 h of a sample), yet above the sag of a
  // mid-edge insertion on the curved objects of the paper's categories.
  double t_beta_spacing = 3.0;
  // t_alpha (step 18), units of h: stop when eps(G) < t_alpha. eps(G) cannot fall to 0: a neuron on
  // a surface sampled every h is on average ~0.38 h from the nearest sample on a square grid, ~1 h
  // on uniformly random samples, more with depth noise. On synthetic 1000-point views (grid and
  // random sampling, 0-3 mm noise; tests/bench) eps(G)/h levels off at 0.35-0.62 within ~10-30
  // epochs; 0.7 h stops once the curve has flattened to within ~15% of that floor in the worst of
  // these cases. A cloud whose floor is higher runs to max_epochs (GngRun::reached_t_alpha = false).
  // 0 = always run max_epochs (the paper's Figs. 4-6).
  double t_alpha_spacing = 0.7;
  int max_epochs = 100;   // cap (the paper's longest run is 100 epochs, Figs. 4-6)
  int min_epochs = 1;     // epochs before t_alpha may stop the run (1 = the paper's rule)
  int max_neurons = 1000;  // safety cap on the network size (never reached by the defaults on 1000 points)
  // Step 17: Gaussian noise added to every buffered original point for the next epoch. The paper's
  // footnote says "10% Gaussian noise"; we read it as sigma = 10% of h (per axis, metres) - "mild
  // noise" (Sec. IV-B); 10% of the object's size would be several centimetres, far from mild.
  bool noise_each_epoch = true;     // false = the left network of Fig. 5
  double noise_sigma_spacing = 0.1;  // sigma, units of h, >= 0
  // Step 16: refinement re-fires the points "at a high curvature" once per epoch. Curvature = PCL's
  // surface variation lambda0 / (lambda0 + lambda1 + lambda2) of the k nearest original points (in
  // [0, 1/3]); computed once on the original points (the noisy copies keep their point's value).
  bool refine = true;
  int curvature_k = 20;                // neighbours, >= 3 (a choice: ~2 h radius on a rendered view)
  double curvature_threshold = 0.05;   // surface variation above which a point is refined (a choice:
                                       // flat or gently curved patches stay below ~0.02, box edges
                                       // and cup rims exceed ~0.1)
  int min_points = 20;                 // fewer finite points fail the sample (a choice); >= 3

  Status Validate() const;
  GngConfig Config() const;

  template <class F>
  void VisitFields(F&& f) {
    f("eps_b", eps_b);
    f("eps_n", eps_n);
    f("a_max", a_max);
    f("alpha", alpha);
    f("d", d);
    f("error_measure", error_measure);
    f("t_gamma_spacing", t_gamma_spacing);
    f("t_beta_spacing", t_beta_spacing);
    f("t_alpha_spacing", t_alpha_spacing);
    f("max_epochs", max_epochs);
    f("min_epochs", min_epochs);
    f("max_neurons", max_neurons);
    f("noise_each_epoch", noise_each_epoch);
    f("noise_sigma_spacing", noise_sigma_spacing);
    f("refine", refine);
    f("curvature_k", curvature_k);
    f("curvature_threshold", curvature_threshold);
    f("min_points", min_points);
  }
};

/// One grown network and how it got there.
struct GngRun {
  std::vector<Eigen::Vector3f> neurons;        // metres, input frame
  std::vector<Eigen::Vector2i> edges;          // indices into neurons, i < j, sorted
  std::vector<Eigen::Vector3i> triangles;      // 3-cliques, counter-clockwise seen from the origin
  std::vector<float> mean_shortest_path_m;     // per neuron: mean APSP length over its component
  // Per epoch (index 0 = after epoch 1). Fritzke: an epoch is |P| signals; a run stopped by
  // max_neurons mid-epoch records that partial epoch last.
  std::vector<double> eps_history_m;           // eps(G), Eq. 1, against the original points, metres
  std::vector<int> num_nodes_history;
  std::vector<int> num_edges_history;
  double spacing_m = 0.0;       // h, mean nearest-neighbour distance of the input, metres
  int num_input_points = 0;
  int num_refine_points = 0;    // modified: points above curvature_threshold
  int epochs = 0;               // epochs run (Fritzke: including a final partial one)
  long long signals = 0;        // signals fired in total (incl. refinement)
  bool reached_t_alpha = false;  // modified: stopped by eps(G) < t_alpha (false: max_epochs)
  StageTimes times;             // "preprocess" (spacing, curvature), "gng", "triangles", "apsp"
};

/// Runs Algorithm 2 on `points` (finite, metres). Random draws from Rng(StreamSeed(seed, name,
/// "init" | "signals" | "noise")) with name "p14_gng_modified". Errors: fewer than
/// params.min_points points, or all points identical (h = 0).
Result<GngRun> RunModifiedGng(const std::vector<Eigen::Vector3f>& points, const ModifiedGngParams& params,
                              uint64_t seed);
/// Runs Algorithm 1 (signals drawn uniformly with replacement; stop at max_neurons or max_epochs).
Result<GngRun> RunFritzkeGng(const std::vector<Eigen::Vector3f>& points, const FritzkeGngParams& params,
                             uint64_t seed);

/// The run as a ReconstructionResult (mesh = neurons + triangles, edges, vertex_values = APSP mean,
/// traces eps_g / num_nodes / num_edges, times).
ReconstructionResult ToReconstructionResult(GngRun run);

class FritzkeGngReconstructor final : public SurfaceReconstructor {
 public:
  static constexpr const char* kName = "p14_gng_fritzke";
  static Result<std::unique_ptr<SurfaceReconstructor>> Create(const nlohmann::json& params);
  /// REQUIRES: params.Validate().ok() (checked).
  explicit FritzkeGngReconstructor(const FritzkeGngParams& params);
  std::string Name() const override { return kName; }
  nlohmann::json ParamsJson() const override;
  /// Stages: sanitize, preprocess, gng, triangles, apsp.
  ReconstructionResult Reconstruct(const Sample& sample) const override;

 private:
  FritzkeGngParams params_;
};

class ModifiedGngReconstructor final : public SurfaceReconstructor {
 public:
  static constexpr const char* kName = "p14_gng_modified";
  static Result<std::unique_ptr<SurfaceReconstructor>> Create(const nlohmann::json& params);
  /// REQUIRES: params.Validate().ok() (checked).
  explicit ModifiedGngReconstructor(const ModifiedGngParams& params);
  std::string Name() const override { return kName; }
  nlohmann::json ParamsJson() const override;
  /// Stages: sanitize, preprocess, gng, triangles, apsp.
  ReconstructionResult Reconstruct(const Sample& sample) const override;

 private:
  ModifiedGngParams params_;
};

}  // namespace perceptbench::p14
