// Two measurement models for p10's particle filter beside Eqs. 9-11 on planes (likelihood.h), both
// through Eq. 10's mixture (LikelihoodTerms) and Eq. 11's sum of logs:
//  - a dense point map: the planar map sampled on a regular grid into a PCL k-d tree, Eq. 9's distance
//    the nearest map point's (issue 24 "Beyond": does "planes suffice"?);
//  - the rendered ("projective") likelihood the paper names as future work (Sec. V): the map rendered
//    depth-only from each particle's camera at the filter's pixel-grid size, Eq. 10 on the difference
//    between the measured and the rendered depth at each grid pixel.
// Frames: level frame (x forward, z up, floor at z = 0 below the base), world z up, metres.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "datasets/core/camera.h"
#include "datasets/core/image.h"
#include "datasets/core/status.h"
#include "datasets/mesh.h"
#include "methods/p10_rgbd_mcl/likelihood.h"
#include "methods/p10_rgbd_mcl/planes.h"

namespace perceptbench {
class DepthViewRenderer;
}

namespace perceptbench::p10 {

/// Regular samples of every polygon (a grid of `spacing_m` in the plane's basis, points inside the
/// hull; a polygon smaller than one cell gives its centroid). REQUIRES: spacing_m > 0.
std::vector<Eigen::Vector3f> SamplePolygons(const std::vector<PlanarPolygon>& polygons, double spacing_m);

/// The dense point map behind a PCL k-d tree (pcl::KdTreeFLANN, built once).
class PointMapLikelihood {
 public:
  /// Errors: no sample (an empty map).
  static Result<std::unique_ptr<PointMapLikelihood>> Create(const std::vector<PlanarPolygon>& polygons,
                                                            double spacing_m);
  ~PointMapLikelihood();
  size_t size() const;
  /// Eq. 11 with Eq. 9's distance to the nearest map point, for level-frame points (4 x N homogeneous)
  /// under the particle's planar pose (x, y, yaw) at floor height floor_z_m.
  double LogLikelihood(const Eigen::Matrix4Xf& points_level, const Eigen::Vector3d& xytheta, double floor_z_m,
                       const LikelihoodTerms& terms) const;

 private:
  struct Tree;
  explicit PointMapLikelihood(std::unique_ptr<Tree> tree);
  std::unique_ptr<Tree> tree_;
};

/// The map rendered depth-only from each particle (its own OSMesa renderer: use it on the thread that
/// created it), one view per draw: the fastest of renderers/depth_views.h's methods at 150 and 1000
/// particles (README, p10_rgbd_mcl_bench), and bit for bit a Renderer::Render of each view.
class ProjectiveLikelihood {
 public:
  /// Creates the renderer and uploads the map's mesh. Errors: no renderer, a mesh it rejects.
  static Result<std::unique_ptr<ProjectiveLikelihood>> Create(const Mesh& map);
  ~ProjectiveLikelihood();
  /// One log-likelihood per particle: the depth's grid pixels (grid_columns x grid_rows, pixel (u, v) =
  /// ((c + 0.5) W / columns, (r + 0.5) H / rows) as the planar likelihood's grid) against views of
  /// the map at that size from T_world_level(particle) * T_level_camera. A grid pixel without a measured
  /// return is skipped; one without a rendered return counts at r_max. `*points` = measured returns used.
  Result<std::vector<double>> LogLikelihoods(const DepthImage& depth, const CameraIntrinsics& k,
                                             const Eigen::Matrix4d& T_level_camera, int grid_columns, int grid_rows,
                                             const std::vector<Eigen::Vector3d>& particles, double floor_z_m,
                                             const LikelihoodTerms& terms, size_t* points);

 private:
  ProjectiveLikelihood() = default;
  std::unique_ptr<DepthViewRenderer> renderer_;
  int mesh_ = -1;
  std::vector<float> rendered_;  // the views' depth, view-major (reused across frames)
};

/// The intrinsics of a columns x rows image over the same field of view as `k` (pixel centres of the
/// small image on the large image's (c + 0.5) W / columns).
CameraIntrinsics GridIntrinsics(const CameraIntrinsics& k, int columns, int rows);

}  // namespace perceptbench::p10
