// pcl_greedy_projection: PCL's greedy projection triangulation (pcl::GreedyProjectionTriangulation;
// Marton, Rusu, Beetz, "On Fast Surface Reconstruction Methods for Large and Noisy Datasets",
// ICRA 2009) of the view, after the shared voxel grid + normals preprocessing. A standard
// triangulation baseline for paper p14's ground-truth comparison (issue: "PCL's standard
// triangulations").
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <memory>
#include <string>

#include "datasets/core/status.h"
#include "methods/api/surface_reconstructor.h"

namespace perceptbench {

/// Defaults are those of PCL's tutorial "Fast triangulation of unordered point clouds" unless noted.
struct GreedyProjectionParams {
  // ---- preprocessing (methods/api/oriented_cloud.h) ----
  double voxel_leaf_m = 0.005;     // metres; 0 = none. Not in the tutorial: evens the density (a choice)
  double normal_radius_m = 0.015;  // metres, > voxel_leaf_m. The tutorial uses 20 nearest neighbours
                                   // instead; a radius keeps it consistent with pcl_vfh_nn (a choice)
  int min_points = 20;             // fewer usable points fail the sample (a choice); >= 3
  // ---- pcl::GreedyProjectionTriangulation ----
  double search_radius_m = 0.025;    // maximal triangle edge length, metres (tutorial 0.025)
  double mu = 2.5;                   // neighbour distance multiplier, relative to the local density (tutorial 2.5)
  int max_nearest_neighbors = 100;   // neighbours considered per point (tutorial 100)
  double max_surface_angle_deg = 45.0;  // normals deviating more are not connected (tutorial pi/4)
  double min_angle_deg = 10.0;       // minimal triangle angle (tutorial pi/18)
  double max_angle_deg = 120.0;      // maximal triangle angle (tutorial 2 pi/3)
  bool normal_consistency = false;   // assume consistently oriented normals (tutorial false)

  Status Validate() const;

  template <class F>
  void VisitFields(F&& f) {
    f("voxel_leaf_m", voxel_leaf_m);
    f("normal_radius_m", normal_radius_m);
    f("min_points", min_points);
    f("search_radius_m", search_radius_m);
    f("mu", mu);
    f("max_nearest_neighbors", max_nearest_neighbors);
    f("max_surface_angle_deg", max_surface_angle_deg);
    f("min_angle_deg", min_angle_deg);
    f("max_angle_deg", max_angle_deg);
    f("normal_consistency", normal_consistency);
  }
};

class GreedyProjectionReconstructor final : public SurfaceReconstructor {
 public:
  static constexpr const char* kName = "pcl_greedy_projection";

  static Result<std::unique_ptr<SurfaceReconstructor>> Create(const nlohmann::json& params);
  /// REQUIRES: params.Validate().ok() (checked).
  explicit GreedyProjectionReconstructor(const GreedyProjectionParams& params);

  std::string Name() const override { return kName; }
  nlohmann::json ParamsJson() const override;
  /// Mesh vertices = the preprocessed points (with their normals), triangles as PCL returns them;
  /// no graph edges, no per-vertex values, no traces. Stages: sanitize, downsample, normals,
  /// triangulation. A cloud that yields no triangle is a failed status.
  ReconstructionResult Reconstruct(const Sample& sample) const override;

 private:
  GreedyProjectionParams params_;
};

}  // namespace perceptbench
