// Algorithm 1 of p10 (Fallon and Leonard 2012, Sec. II-A, "Kinect Plane Extraction"): from one RGB-D
// frame, the large planes: drop points beyond 5 m, down-sample to 30 cm voxels, then repeatedly take
// the largest RANSAC plane (3 cm), keep its largest connected part, and retain it when its area
// exceeds 1 m^2 (with the median colour of its points).
//
// Camera frame (x right, y down, z forward), metres.
#pragma once

#include <array>
#include <utility>
#include <vector>

#include "datasets/core/camera.h"
#include "datasets/core/image.h"
#include "datasets/core/status.h"
#include "methods/p10_rgbd_mcl/planes.h"

namespace perceptbench::p10 {

/// The loop condition of Algorithm 1: printed "while 30% of points remain or the last extracted
/// plane was greater than 1 m^2" (kPrintedOr), or the two joined by "and" (kAnd).
enum class StopRule { kPrintedOr, kAnd };
inline std::array<std::pair<StopRule, const char*>, 2> EnumNames(StopRule) {
  return {{{StopRule::kPrintedOr, "printed_or"}, {StopRule::kAnd, "and"}}};
}

struct PlaneExtractionParams {
  double max_depth_m = 5.0;         // Sec. II-A: "discard all points beyond 5 m" (depth along camera z)
  double voxel_m = 0.30;            // Sec. II-A: voxel tree leaf 30 cm
  double ransac_threshold_m = 0.03; // Sec. II-A: RANSAC inlier distance 3 cm
  // Not in the paper: RANSAC iterations. A plane holding 20 % of the voxels is found by 1000
  // three-point draws with probability 1 - (1 - 0.2^3)^1000 > 0.9996.
  int ransac_iterations = 1000;
  double min_area_m2 = 1.0;              // Sec. II-A: retain planes greater than 1 m^2
  double min_remaining_fraction = 0.3;   // Sec. II-A: "while 30% of points remain"
  StopRule stop_rule = StopRule::kPrintedOr;
  // Not in the paper: a cap on the loop (the printed "or" need not terminate); 10 is above the
  // 3-8 planes a frame the paper reports.
  int max_iterations = 10;
  // Pixels read: every pixel_stride-th column and row (1: the full 640 x 480 frame, as the paper).
  int pixel_stride = 1;
  // Support points kept per plane for Algorithm 2 (memory only; weights keep the point counts).
  int max_support = 400;

  Status Validate() const;
  template <class F>
  void VisitFields(F&& f) {
    f("max_depth_m", max_depth_m);
    f("voxel_m", voxel_m);
    f("ransac_threshold_m", ransac_threshold_m);
    f("ransac_iterations", ransac_iterations);
    f("min_area_m2", min_area_m2);
    f("min_remaining_fraction", min_remaining_fraction);
    f("stop_rule", stop_rule);
    f("max_iterations", max_iterations);
    f("pixel_stride", pixel_stride);
    f("max_support", max_support);
  }
};

struct PlaneExtraction {
  std::vector<PlanarPolygon> planes;  // retained planes, camera frame, in extraction order
  int iterations = 0;                 // RANSAC rounds run
  size_t voxels = 0;                  // voxels after the cut and the down-sampling
};

/// Algorithm 1 on one frame. `rgb` may be empty (colours stay 0). Largest connected part: the
/// inlier voxels' largest 26-connected component on the voxel lattice (the paper gives no
/// tolerance; a gap of one empty 30 cm voxel separates). Area and the refined plane come from the
/// full-resolution points of that component's voxels within the RANSAC distance of its plane (the
/// voxel centroids' hull falls short of a face by up to a voxel on each side).
/// Errors: bad params, a depth image whose size differs from the intrinsics'.
Result<PlaneExtraction> ExtractPlanes(const DepthImage& depth, const RgbImage& rgb, const CameraIntrinsics& k,
                                      const PlaneExtractionParams& params);

/// The polygon moved by T (p' = T p): normal, offset, centroid, hull and support.
PlanarPolygon TransformPolygon(const PlanarPolygon& poly, const Pose& T);

}  // namespace perceptbench::p10
