// pcl_poisson: PCL's Poisson surface reconstruction (pcl::Poisson; Kazhdan, Bolitho, Hoppe, "Poisson
// Surface Reconstruction", SGP 2006) of the view, after the shared voxel grid + normals preprocessing
// (normals point towards the sensor = out of the object for a view from outside). A standard
// triangulation baseline for paper p14's ground-truth comparison.
//
// Poisson always returns a closed surface, so on a single partial view it invents the unseen back
// of the object. As is usual for Poisson on partial scans (Kazhdan's density trimming, here by
// distance instead), triangles whose centroid is farther than trim_distance_m from every input point
// are removed and unused vertices dropped; trim_distance_m = 0 keeps the closed surface.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <memory>
#include <string>

#include "datasets/core/status.h"
#include "methods/api/surface_reconstructor.h"

namespace perceptbench {

/// Defaults are pcl::Poisson's own unless noted.
struct PoissonParams {
  // ---- preprocessing (methods/api/oriented_cloud.h), as pcl_greedy_projection ----
  double voxel_leaf_m = 0.005;     // metres; 0 = none (a choice, as pcl_greedy_projection)
  double normal_radius_m = 0.015;  // metres, > voxel_leaf_m (a choice, as pcl_greedy_projection)
  int min_points = 20;             // fewer usable points fail the sample (a choice); >= 3
  // ---- pcl::Poisson ----
  int depth = 8;                   // octree depth (PCL default 8; 2^8 cells across 1.1x the bounding cube)
  int min_depth = 2;               // PCL default
  double point_weight = 4.0;       // screening weight (PCL default 4)
  double scale = 1.1;              // reconstruction cube / bounding cube (PCL default 1.1)
  double samples_per_node = 1.0;   // PCL default 1 (Kazhdan: 1-5 noise-free, 15-20 noisy)
  int degree = 2;                  // B-spline degree (PCL default 2)
  // ---- trimming of the invented surface (not part of pcl::Poisson) ----
  double trim_distance_m = 0.005;  // metres; 0 = no trimming. One voxel leaf: keeps the surface
                                   // spanning the sampled area, drops the hallucinated back (a choice)

  Status Validate() const;

  template <class F>
  void VisitFields(F&& f) {
    f("voxel_leaf_m", voxel_leaf_m);
    f("normal_radius_m", normal_radius_m);
    f("min_points", min_points);
    f("depth", depth);
    f("min_depth", min_depth);
    f("point_weight", point_weight);
    f("scale", scale);
    f("samples_per_node", samples_per_node);
    f("degree", degree);
    f("trim_distance_m", trim_distance_m);
  }
};

class PoissonReconstructor final : public SurfaceReconstructor {
 public:
  static constexpr const char* kName = "pcl_poisson";

  static Result<std::unique_ptr<SurfaceReconstructor>> Create(const nlohmann::json& params);
  /// REQUIRES: params.Validate().ok() (checked).
  explicit PoissonReconstructor(const PoissonParams& params);

  std::string Name() const override { return kName; }
  nlohmann::json ParamsJson() const override;
  /// Thread-safe, but concurrent calls run their Poisson stage one at a time (PCL's Poisson keeps
  /// static state and crashes when run concurrently).
  /// Mesh = the (trimmed) Poisson iso-surface, vertices compacted; no edges, values or traces.
  /// Stages: sanitize, downsample, normals, poisson, trim. No triangle left is a failed status.
  ReconstructionResult Reconstruct(const Sample& sample) const override;

 private:
  PoissonParams params_;
};

}  // namespace perceptbench
