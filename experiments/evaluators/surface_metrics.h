// Ground-truth scores of a reconstructed surface (used by p14, "beyond the paper": the paper had no true
// surface; our clouds are rendered from known meshes, so we have one). Pure functions over meshes and
// point sets, Eigen only. Units: metres; any common frame (the family uses the camera frame).
//
// Definitions (stated because papers differ):
//   accuracy     d(r, T) for r sampled on the reconstruction R (triangles; its vertices when it has none),
//                T = the visible part of the true mesh (its triangles that carry a visible point).
//   completeness d(t, R) for t in the visible true surface points (the noise-free render's points).
//   chamfer      (mean accuracy + mean completeness) / 2, the convention of evaluators::PointSetDistances.
//   hausdorff    max(max accuracy, max completeness) (symmetric Hausdorff on these samples).
//   coverage     fraction of visible true points with d(t, R) <= coverage_tolerance_m.
// Point-to-surface distances are exact point-to-triangle distances (Ericson, "Real-Time Collision
// Detection", 2005, Sec. 5.1.5), not nearest-sample distances, so a plane shifted by s scores s.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "datasets/core/status.h"
#include "datasets/mesh.h"

namespace perceptbench::evaluators {

/// Exact closest-point queries against the triangles of a mesh; a uniform grid over the triangles'
/// bounding boxes with ring-by-ring search keeps a query near O(1) for evenly sized triangles.
/// Immutable after construction; safe to query from several threads.
class TriangleMeshDistance {
 public:
  /// Copies the triangles of `mesh` (degenerate triangles are kept; their distance is to the segment /
  /// point they collapse to). REQUIRES: mesh.Validate().ok() (indices in range, finite vertices).
  explicit TriangleMeshDistance(const Mesh& mesh);

  /// Exact distance from `p` to the nearest triangle; +inf when there are no triangles. `triangle`
  /// (may be null) receives that triangle's index in mesh.triangles, or -1.
  double Distance(const Eigen::Vector3d& p, int* triangle = nullptr) const;

  size_t size() const { return tris_.size(); }

 private:
  struct Tri {
    Eigen::Vector3d a, b, c;
  };
  std::vector<Tri> tris_;
  std::vector<int> cell_start_;  // triangles of cell k: cell_items_[cell_start_[k] .. cell_start_[k+1])
  std::vector<int> cell_items_;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  double cell_ = 1.0;
  int dims_[3] = {1, 1, 1};
};

/// Exact distance from p to triangle (a, b, c); degenerate triangles fall back to segments.
double PointTriangleDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                             const Eigen::Vector3d& c);

/// Deterministic samples of a mesh's triangles: each triangle is split into n x n barycentric
/// sub-triangles with n = ceil(longest edge / spacing_m) (at most 64), and their centroids are
/// returned, followed by every vertex used by a triangle. A mesh without triangles gives its vertices.
/// REQUIRES: spacing_m > 0.
std::vector<Eigen::Vector3d> SampleMeshSurface(const Mesh& mesh, double spacing_m);

/// The sub-mesh of `truth` made of the triangles nearest to at least one of `visible_points` within
/// `max_distance_m` (same vertices, fewer triangles).
Mesh VisibleSubmesh(const Mesh& truth, const std::vector<Eigen::Vector3d>& visible_points, double max_distance_m);

/// Shape quality of a mesh's triangles.
struct TriangleQuality {
  size_t triangles = 0;
  double mean_radius_ratio = 0.0;  // 2 r_in / r_circ: 1 equilateral, 0 degenerate (Pebay & Baker 2003)
  double mean_min_angle_deg = 0.0; // smallest interior angle, degrees (60 for equilateral)
  double fraction_skinny = 0.0;    // fraction with radius ratio < 0.5
  double total_area_m2 = 0.0;
};
/// Zeros (triangles = 0) for a mesh without triangles.
TriangleQuality ComputeTriangleQuality(const Mesh& mesh);

struct SurfaceScoreOptions {
  double sample_spacing_m = 0.002;       // reconstruction sampling for accuracy, metres (2 mm, below the
                                         // Kinect's ~1.9 mm pixel footprint at 1 m; a choice)
  double coverage_tolerance_m = 0.005;   // coverage counts visible points within this of R (5 mm; a choice)
  double visible_tolerance_m = 0.001;    // a render point within this of a true triangle makes it visible
  Status Validate() const;
};

struct SurfaceScore {
  double accuracy_mean_m = 0.0, accuracy_max_m = 0.0;
  double completeness_mean_m = 0.0, completeness_max_m = 0.0;
  double chamfer_m = 0.0, hausdorff_m = 0.0;
  double coverage = 0.0;            // [0, 1]
  size_t reconstruction_samples = 0, visible_points = 0, visible_triangles = 0;
  TriangleQuality quality;
};

/// Scores `reconstruction` (its triangles, or its vertices when it has none) against the true mesh
/// `truth` and the points of the true surface that the sensor saw (`visible_points`, all in one frame).
/// Errors (kInvalidInput): empty reconstruction, no visible point, invalid meshes or options,
/// non-finite points.
Result<SurfaceScore> ScoreSurface(const Mesh& reconstruction, const Mesh& truth,
                                  const std::vector<Eigen::Vector3d>& visible_points,
                                  const SurfaceScoreOptions& options = {});

}  // namespace perceptbench::evaluators
