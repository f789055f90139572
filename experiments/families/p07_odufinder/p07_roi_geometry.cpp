// Mode A's ROI geometry (p07_roi_geometry.h).
#include "experiments/families/p07_odufinder/p07_roi_geometry.h"

#include <cmath>
#include <random>

namespace perceptbench::experiments::p07 {

double BoxIou(const PixelBox& a, const PixelBox& b) {
  const PixelBox inter{std::max(a.u0, b.u0), std::max(a.v0, b.v0), std::min(a.u1, b.u1), std::min(a.v1, b.v1)};
  const double i = inter.Area(), u = a.Area() + b.Area() - i;
  return u > 0 ? i / u : 0.0;
}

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
