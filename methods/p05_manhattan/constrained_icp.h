// p05 Sec. III-C: the geometric-constrained ICP, frame to map. One ICP whose correspondences are
// restricted to map points of the same label (an "X Axis" pixel pairs only with "X Axis" map points,
// and so on; one k-d tree per label). Each iteration: nearest same-label neighbours, then the rigid
// update with the rotation by SVD of the centred cross-covariance and the translation by least
// squares given it (Kabsch / Umeyama without scale); at most 20 iterations; the previous pose as the
// start, no motion model.
//
// Not in the paper, named fields with documented defaults: the correspondence distance, the
// convergence test, whether "None" pixels take part, and the fewest correspondences of a usable frame.
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <vector>

#include "datasets/core/camera.h"
#include "datasets/core/status.h"
#include "methods/api/manhattan_estimator.h"
#include "methods/api/nearest_point_tree.h"

namespace perceptbench::p05 {

/// Points with their labels (same length), in one frame (camera or map), metres.
struct LabeledPoints {
  std::vector<Eigen::Vector3f> points;
  std::vector<ManhattanLabel> labels;
  size_t size() const { return points.size(); }
};

/// The finite, labelled pixels of a grid (label kNone kept only when keep_none).
LabeledPoints LabeledPointsOf(const OrientedGrid& grid, const std::vector<ManhattanLabel>& labels, bool keep_none);

/// One k-d tree per label over map points (frame "map"): NearestPointTree, FLANN's tree and answers
/// (as SerialKdTree's single nearest neighbours). Immutable once built; concurrent const searches are
/// safe.
class LabeledIndex {
 public:
  explicit LabeledIndex(const LabeledPoints& map);
  /// The nearest map point of `label` to `query`: false when that label has no points.
  bool Nearest(ManhattanLabel label, const Eigen::Vector3f& query, Eigen::Vector3f* point, float* squared_m2) const;
  /// The same point when its squared distance is below `bound_m2` (NearestPointTree::NearestBelow,
  /// whose margin the bound must carry), else false.
  bool NearestBelow(ManhattanLabel label, const Eigen::Vector3f& query, float bound_m2, Eigen::Vector3f* point,
                    float* squared_m2) const;
  /// NearestPointTree::NearestTwoBelow per label: also a lower bound on every other point's squared
  /// distance.
  bool NearestTwoBelow(ManhattanLabel label, const Eigen::Vector3f& query, float bound_m2, Eigen::Vector3f* point,
                       float* squared_m2, float* other_m2) const;
  size_t size(ManhattanLabel label) const;

 private:
  struct PerLabel {
    std::vector<float> xyz;  // n x 3
    std::unique_ptr<NearestPointTree> tree;
  };
  std::array<PerLabel, 4> per_label_;  // indexed by ManhattanLabel
};

struct ConstrainedIcpParams {
  int max_iterations = 20;  // paper Sec. III-C: "at most 20 iterations (typically 5-7)"
  /// Not in the paper: pairs farther apart are dropped. 0.2 m covers a frame-to-frame motion of
  /// 0.3-1 m/s at 6 processed frames/s (0.05-0.17 m) with the previous pose as the start.
  double max_correspondence_m = 0.2;
  /// Not in the paper: stop when an iteration moves the frame by less than both (1 mm, 0.01 deg:
  /// a tenth of the test's and an order below the 2.5 cm map cell).
  double converged_translation_m = 0.001;
  double converged_rotation_deg = 0.01;
  /// Not in the paper ("None" pixels' role is not stated): false = only X/Y/Z pixels take part, so
  /// every pair obeys the constraint.
  bool use_none = false;
  /// Not in the paper: fewer pairs in an iteration fail the frame (6 independent constraints, with
  /// a margin of 10x for noise).
  int min_correspondences = 60;
  /// Not in the paper (it registers "all Kinect points"): > 0 replaces the frame's points by their
  /// per-label centroids in cubic cells of this edge (metres) before the ICP, for speed (the map's
  /// 2.5 cm cells hold nothing finer); 0 keeps every point.
  double frame_cell_m = 0.0;

  Status Validate() const;
  template <class F>
  void VisitFields(F&& f) {
    f("max_iterations", max_iterations);
    f("max_correspondence_m", max_correspondence_m);
    f("converged_translation_m", converged_translation_m);
    f("converged_rotation_deg", converged_rotation_deg);
    f("use_none", use_none);
    f("min_correspondences", min_correspondences);
    f("frame_cell_m", frame_cell_m);
  }
};

struct ConstrainedIcpResult {
  Pose T_map_camera = Pose::Identity();  // the start when status is not ok
  int iterations = 0;
  int correspondences = 0;  // pairs in the last iteration
  double rms_m = 0.0;       // RMS pair distance before the last update, metres
  bool converged = false;   // the convergence test held before max_iterations
  Status status;
};

/// Per label, the centroid of the points in each cubic cell of edge `cell_m` (metres, > 0), in the
/// order the cells are first met (deterministic).
LabeledPoints ThinToCells(const LabeledPoints& points, double cell_m);

/// Aligns `frame` (camera frame) to `map` from `T_map_camera_start`. Errors (status): too few pairs.
ConstrainedIcpResult ConstrainedIcp(const LabeledIndex& map, const LabeledPoints& frame, const Pose& T_map_camera_start,
                                    const ConstrainedIcpParams& params);

}  // namespace perceptbench::p05
