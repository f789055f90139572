// Per-pixel normal quality against the renderer's exact normals (p05 Fig. 3: "adequate results within
// planes", "artifacts on depth edges", "a margin around the outer boundaries"). Pixels are split by
// the truth into three disjoint classes, and an estimate is scored per class:
//   border  within border_px of the image's edge (the integral image's margin, Fig. 3 text);
//   planar  every pixel with a true normal in the (2 r + 1)^2 window (r = planar_radius_px) has one
//           within planar_angle_deg of the centre's: the inside of a planar patch (holes ignored);
//   edge    the rest: near a crease or a depth edge of the truth.
// Error of a normal: the angle to the true normal, degrees (normals have a side: both face the camera).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace perceptbench {

enum class NormalPixelClass : uint8_t { kNoTruth = 0, kPlanar = 1, kEdge = 2, kBorder = 3 };

struct NormalClassParams {
  // How far the integral image's window reads (normals.h: window_px 10): PCL 1.13's average 3D
  // gradient sums central differences (+-1 px) over a window from -5 to +4 px.
  int planar_radius_px = 6;
  double planar_angle_deg = 1.0;    // a truth bend below this is the same plane
  // The margin the paper sees: PCL 1.13's BORDER_POLICY_IGNORE leaves int(normal smoothing size)
  // pixels (the whole 10 px window, not its half) without normals (integral_image_normal.hpp,
  // computeFeatureFull).
  int border_px = 10;
};

/// The class of each pixel (row-major, width x height) from its true unit normal (NaN or zero: none).
std::vector<NormalPixelClass> ClassifyNormalPixels(const std::vector<Eigen::Vector3f>& truth, int width, int height,
                                                   const NormalClassParams& params);

/// Sums of one class's scores.
struct NormalErrorSums {
  int64_t pixels = 0;        // of the class
  int64_t estimated = 0;     // with an estimate
  int64_t within = 0;        // estimate within `within_deg` of the truth
  double error_deg = 0.0;    // sum of the estimated pixels' errors
  void Add(const NormalErrorSums& o);
};

/// Per class (index = NormalPixelClass), the scores of `estimate` (NaN: no estimate) at `within_deg`.
std::vector<NormalErrorSums> ScoreNormals(const std::vector<Eigen::Vector3f>& estimate,
                                          const std::vector<Eigen::Vector3f>& truth,
                                          const std::vector<NormalPixelClass>& classes, double within_deg);

}  // namespace perceptbench
