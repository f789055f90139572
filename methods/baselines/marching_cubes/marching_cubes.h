// pcl_marching_cubes: PCL's marching cubes over Hoppe et al.'s signed distance (pcl::MarchingCubesHoppe;
// Hoppe, DeRose, Duchamp, McDonald, Stuetzle, "Surface Reconstruction from Unorganized Points",
// SIGGRAPH 1992: distance to the tangent plane of the nearest oriented point) of the view, after the
// shared voxel grid + normals preprocessing. A standard triangulation baseline for paper p14's
// ground-truth comparison. Voxels farther than distance_ignore_m from every point are left out, so
// the partial view is not closed into invented surfaces, and triangles farther than trim_distance_m
// from every point are dropped. PCL emits three vertices per triangle; coincident vertices are merged.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <memory>
#include <string>

#include "datasets/core/status.h"
#include "methods/api/surface_reconstructor.h"

namespace perceptbench {

struct MarchingCubesParams {
  // ---- preprocessing (methods/api/oriented_cloud.h), as pcl_greedy_projection ----
  double voxel_leaf_m = 0.005;     // metres; 0 = none (a choice, as pcl_greedy_projection)
  double normal_radius_m = 0.015;  // metres, > voxel_leaf_m (a choice, as pcl_greedy_projection)
  int min_points = 20;             // fewer usable points fail the sample (a choice); >= 3
  // ---- pcl::MarchingCubesHoppe ----
  double grid_cell_m = 0.004;       // voxel side of the distance grid, metres (a choice: a little finer
                                    // than the 5 mm point spacing after the voxel grid)
  int max_grid_resolution = 160;    // cells per axis at most (memory/time cap; the cell grows instead)
  double distance_ignore_m = 0.008;  // voxels farther than this from every point are ignored (PCL
                                     // default -1 = none, which closes partial views; 2 cells, a choice)
  double percentage_extend_grid = 0.05;  // grid margin around the bounding box (PCL default 0; a choice
                                         // so the surface is not clipped at the box)
  double iso_level = 0.0;           // PCL default
  // ---- trimming (not part of PCL) ----
  double trim_distance_m = 0.004;   // triangles whose centroid is farther than this from every point are
                                    // dropped, metres; 0 = none. Hoppe's distance to the nearest tangent
                                    // plane changes sign across the rim of a partial view and leaves
                                    // "skirts" there (Hoppe 1992 leaves such voxels undefined; PCL does
                                    // not); one cell's width removes them (a choice)

  Status Validate() const;

  template <class F>
  void VisitFields(F&& f) {
    f("voxel_leaf_m", voxel_leaf_m);
    f("normal_radius_m", normal_radius_m);
    f("min_points", min_points);
    f("grid_cell_m", grid_cell_m);
    f("max_grid_resolution", max_grid_resolution);
    f("distance_ignore_m", distance_ignore_m);
    f("percentage_extend_grid", percentage_extend_grid);
    f("iso_level", iso_level);
    f("trim_distance_m", trim_distance_m);
  }
};

class MarchingCubesReconstructor final : public SurfaceReconstructor {
 public:
  static constexpr const char* kName = "pcl_marching_cubes";

  static Result<std::unique_ptr<SurfaceReconstructor>> Create(const nlohmann::json& params);
  /// REQUIRES: params.Validate().ok() (checked).
  explicit MarchingCubesReconstructor(const MarchingCubesParams& params);

  std::string Name() const override { return kName; }
  nlohmann::json ParamsJson() const override;
  /// Mesh = the iso-surface (merged vertices); no edges, values or traces. Stages: sanitize,
  /// downsample, normals, marching_cubes, trim. No triangle is a failed status.
  ReconstructionResult Reconstruct(const Sample& sample) const override;

 private:
  MarchingCubesParams params_;
};

}  // namespace perceptbench
