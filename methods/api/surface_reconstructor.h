// Task family "surface reconstruction": a cloud in, a surface (and for GNG a graph) out
// (p14 modified GNG, Fritzke's GNG, PCL's greedy projection / Poisson / marching cubes).
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "datasets/core/status.h"
#include "datasets/mesh.h"
#include "methods/api/sample.h"
#include "methods/api/stage_times.h"

namespace perceptbench {

/// What Reconstruct returns. On failure `status` is not ok and the geometry is empty.
struct ReconstructionResult {
  /// The surface, in the input cloud's frame (metres). For GNG the vertices are the neurons and the
  /// triangles the 3-cliques of the graph; `triangles` may be empty when a method yields only a graph.
  Mesh mesh;
  /// Graph edges between mesh vertices (indices into mesh.vertices, i < j, sorted); empty for pure
  /// triangulation methods.
  std::vector<Eigen::Vector2i> edges;
  /// Optional per-vertex scalar, empty or sized like mesh.vertices (p14: each neuron's mean
  /// all-pairs-shortest-path length over the graph, metres, the colour of its figures).
  std::vector<float> vertex_values;
  /// Named per-iteration series, e.g. "eps_g" (p14 Eq. 1, metres, one value per epoch),
  /// "num_nodes", "num_edges". Keys are stable snake_case.
  std::map<std::string, std::vector<double>> traces;
  Status status;
  StageTimes times;
};

/// A surface reconstruction method. Made by its registered factory from JSON params.
///
/// Thread safety: Reconstruct is const and may be called concurrently. Random draws (e.g. GNG's
/// signal order and noise) come only from Sample::seed, so equal samples give equal results.
class SurfaceReconstructor {
 public:
  virtual ~SurfaceReconstructor() = default;
  /// The registered, stable snake_case name (e.g. "p14_gng_modified").
  virtual std::string Name() const = 0;
  /// The resolved params; Create(Name(), ParamsJson()) gives an identical method.
  virtual nlohmann::json ParamsJson() const = 0;
  /// Reconstructs the surface seen in `sample.cloud`. Never throws or crashes on bad input; an empty,
  /// all-NaN or too small cloud gives a non-ok status.
  virtual ReconstructionResult Reconstruct(const Sample& sample) const = 0;
};

}  // namespace perceptbench
