// Mode A's ROI geometry (p07_roi_geometry.h).
#include "experiments/families/p07_odufinder/p07_roi_geometry.h"

#include <cmath>
#include <random>

namespace perceptbench::experiments::p07 {

Eigen::Isometry3d DrawExtrinsicError(double rotation_deg, double translation_m, Rng& rng) {
  std::normal_distribution<double> n01(0.0, 1.0);
  // A normalised Gaussian vector is uniform on the sphere.
  const auto unit = [&] {
    Eigen::Vector3d d;
    do {
      d = Eigen::Vector3d(n01(rng), n01(rng), n01(rng));
    } while (d.norm() < 1e-9);
    return Eigen::Vector3d(d.normalized());
  };
  Eigen::Isometry3d e = Eigen::Isometry3d::Identity();
  e.linear() = Eigen::AngleAxisd(rotation_deg * M_PI / 180.0, unit()).toRotationMatrix();
  e.translation() = translation_m * unit();
  return e;
}

}  // namespace perceptbench::experiments::p07
