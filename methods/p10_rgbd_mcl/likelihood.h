// The particle likelihood of p10 (Fallon and Leonard 2012, Sec. III-C, Eqs. 9-11): per point the
// distance to the nearest plane of the map (Eq. 9), clipped at r_max; a mixture of a truncated
// normal and a uniform on it (Eq. 10); the product over the points as a sum of logs (Eq. 11).
#pragma once

#include <Eigen/Core>
#include <array>
#include <utility>
#include <vector>

#include "datasets/core/status.h"
#include "methods/p10_rgbd_mcl/planes.h"

namespace perceptbench::p10 {

/// How "sigma_r^2 is estimated to be 0.5 meters" is read.
enum class SigmaReading { kVariance, kStdDev };
inline std::array<std::pair<SigmaReading, const char*>, 2> EnumNames(SigmaReading) {
  return {{{SigmaReading::kVariance, "variance"}, {SigmaReading::kStdDev, "std_dev"}}};
}
/// Eq. 9's "point to plane" distance: to the infinite plane or to the bounded polygon.
enum class DistanceKind { kInfinitePlane, kPolygon };
inline std::array<std::pair<DistanceKind, const char*>, 2> EnumNames(DistanceKind) {
  return {{{DistanceKind::kInfinitePlane, "infinite_plane"}, {DistanceKind::kPolygon, "polygon"}}};
}

struct LikelihoodParams {
  /// Weight of the normal term (Eq. 10 as printed: beta on the Gaussian, 1 - beta on the uniform).
  double beta = 0.01;
  /// sigma_r^2 = 0.5 (Sec. III-C); read as a variance (m^2, the symbol) by default.
  double sigma_r2 = 0.5;
  SigmaReading sigma_reading = SigmaReading::kVariance;
  /// r_max = 3 m: distances beyond it are set to it (Sec. III-C).
  double r_max_m = 3.0;
  /// The paper says "point to plane": the infinite plane by default.
  DistanceKind distance = DistanceKind::kInfinitePlane;

  Status Validate() const;
  template <class F>
  void VisitFields(F&& f) {
    f("beta", beta);
    f("sigma_r2", sigma_r2);
    f("sigma_reading", sigma_reading);
    f("r_max_m", r_max_m);
    f("distance", distance);
  }
  /// sigma_r in metres under the reading.
  double SigmaR() const;
};

/// c_r: the normaliser of N(d; 0, sigma_r^2) truncated to [0, r_max], 1 / (Phi(r_max / sigma_r) - 1/2).
double TruncationConstant(const LikelihoodParams& p);

/// Eq. 10 for one distance d >= 0 (clipped at r_max first): beta c_r N(d; 0, sigma_r^2) + (1 - beta) / r_max.
double PointLikelihood(double d, const LikelihoodParams& p);

/// Eq. 10's terms tabulated once: log p(d) = log(a exp(-d^2 / (2 sigma^2)) + b).
struct LikelihoodTerms {
  double a = 0.0, b = 0.0, inv_two_sigma2 = 0.0, r_max = 0.0;
  explicit LikelihoodTerms(const LikelihoodParams& p);
  double LogP(double d) const;
};

/// The map's planes as rows (n_x, n_y, n_z, -offset) for the vectorised distances of Eq. 9.
using PlaneRows = Eigen::Matrix<float, Eigen::Dynamic, 4, Eigen::RowMajor>;
PlaneRows PlaneRowsOf(const std::vector<PlanarPolygon>& planes, const std::vector<size_t>& subset);

/// Eq. 11: sum over the points (3 x N, world frame) of log Eq. 10 at Eq. 9's distance to the nearest
/// of `planes` (all of them, or only `subset` when it is given for the polygon distance). No plane:
/// every point at r_max.
double LogLikelihood(const Eigen::Matrix3Xf& points_world, const std::vector<PlanarPolygon>& planes,
                     const std::vector<size_t>& subset, const LikelihoodParams& params);

/// The same for infinite planes with the particle's planar pose applied to level-frame points
/// (4 x N homogeneous): rows are transformed instead of points, one small matrix product.
double LogLikelihoodInfinite(const Eigen::Matrix4Xf& points_level, const Eigen::Vector3d& xytheta, double floor_z_m,
                             const PlaneRows& planes, const LikelihoodTerms& terms);

}  // namespace perceptbench::p10
