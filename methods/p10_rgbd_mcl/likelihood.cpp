#include "methods/p10_rgbd_mcl/likelihood.h"

#include <cmath>

#include "datasets/core/param_checks.h"

namespace perceptbench::p10 {
namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

Status LikelihoodParams::Validate() const {
  PB_RETURN_IF_ERROR(params::RequireInRange("beta", beta, 0.0, 1.0));
  PB_RETURN_IF_ERROR(params::RequireGreater("sigma_r2", sigma_r2, 0.0));
  PB_RETURN_IF_ERROR(params::RequireGreater("r_max_m", r_max_m, 0.0));
  return Status::Ok();
}

double LikelihoodParams::SigmaR() const {
  return sigma_reading == SigmaReading::kVariance ? std::sqrt(sigma_r2) : sigma_r2;
}

double TruncationConstant(const LikelihoodParams& p) {
  const double phi = 0.5 * std::erfc(-p.r_max_m / p.SigmaR() / std::sqrt(2.0));  // Phi(r_max / sigma)
  return 1.0 / (phi - 0.5);
}

double PointLikelihood(double d, const LikelihoodParams& p) {
  const double s = p.SigmaR();
  const double x = std::min(std::abs(d), p.r_max_m);
  const double normal = std::exp(-0.5 * x * x / (s * s)) / (s * std::sqrt(2.0 * kPi));
  return p.beta * TruncationConstant(p) * normal + (1.0 - p.beta) / p.r_max_m;
}

LikelihoodTerms::LikelihoodTerms(const LikelihoodParams& p) {
  const double s = p.SigmaR();
  a = p.beta * TruncationConstant(p) / (s * std::sqrt(2.0 * kPi));
  b = (1.0 - p.beta) / p.r_max_m;
  inv_two_sigma2 = 0.5 / (s * s);
  r_max = p.r_max_m;
}

double LikelihoodTerms::LogP(double d) const {
  const double x = std::min(std::abs(d), r_max);
  return std::log(a * std::exp(-x * x * inv_two_sigma2) + b);
}

PlaneRows PlaneRowsOf(const std::vector<PlanarPolygon>& planes, const std::vector<size_t>& subset) {
  PlaneRows rows(subset.size(), 4);
  for (size_t k = 0; k < subset.size(); ++k) {
    const PlanarPolygon& p = planes[subset[k]];
    rows.row(k) << float(p.normal.x()), float(p.normal.y()), float(p.normal.z()), float(-p.offset);
  }
  return rows;
}

double LogLikelihood(const Eigen::Matrix3Xf& points, const std::vector<PlanarPolygon>& planes,
                     const std::vector<size_t>& subset, const LikelihoodParams& params) {
  const LikelihoodTerms terms(params);
  // Each polygon's basis and 2D hull once, not per point.
  struct Flat {
    Eigen::Vector3d u, v;
    std::vector<Eigen::Vector2d> hull;  // the hull's corners in (u, v)
  };
  std::vector<Flat> flat;
  if (params.distance == DistanceKind::kPolygon) {
    for (size_t k : subset) {
      Flat f;
      PlaneBasis(planes[k].normal, &f.u, &f.v);
      for (const Eigen::Vector3d& h : planes[k].hull) f.hull.emplace_back(f.u.dot(h), f.v.dot(h));
      flat.push_back(std::move(f));
    }
  }
  double sum = 0.0;
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    const Eigen::Vector3d p = points.col(i).cast<double>();
    double best = params.r_max_m;
    for (size_t j = 0; j < subset.size(); ++j) {
      const PlanarPolygon& plane = planes[subset[j]];
      const double along = plane.normal.dot(p) - plane.offset;
      double d = std::abs(along);
      if (params.distance == DistanceKind::kPolygon && d < best) {
        const double across = DistanceToConvex2d(flat[j].hull, Eigen::Vector2d(flat[j].u.dot(p), flat[j].v.dot(p)));
        d = std::sqrt(across * across + along * along);
      }
      best = std::min(best, d);
    }
    sum += terms.LogP(best);
  }
  return sum;
}

double LogLikelihoodInfinite(const Eigen::Matrix4Xf& points_level, const Eigen::Vector3d& xytheta, double floor_z_m,
                             const PlaneRows& planes, const LikelihoodTerms& terms) {
  const Eigen::Index n = points_level.cols();
  if (planes.rows() == 0) return double(n) * terms.LogP(terms.r_max);
  // World point = T * level point, so plane row r . T p = (r T) p: the rows in the level frame.
  Eigen::Matrix4f T = Eigen::Matrix4f::Identity();
  const float c = float(std::cos(xytheta.z())), s = float(std::sin(xytheta.z()));
  T(0, 0) = c, T(0, 1) = -s, T(1, 0) = s, T(1, 1) = c;
  T(0, 3) = float(xytheta.x()), T(1, 3) = float(xytheta.y()), T(2, 3) = float(floor_z_m);
  const Eigen::Matrix<float, Eigen::Dynamic, 4> rows = planes * T;
  const Eigen::VectorXf d = (rows * points_level).cwiseAbs().colwise().minCoeff().transpose();
  double sum = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) sum += terms.LogP(d[i]);
  return sum;
}

}  // namespace perceptbench::p10
