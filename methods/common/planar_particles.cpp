#include "methods/common/planar_particles.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <random>

#include "datasets/trajectories/odometry_model.h"

namespace perceptbench {

Status DrawFromGaussianBelief(const PoseBelief& belief, int n, Rng& rng, std::vector<Eigen::Vector3d>* out) {
  const Eigen::Matrix3d& cov = belief.covariance;
  if (!belief.mean.allFinite() || !cov.allFinite()) return InvalidInput("the initial belief is not finite");
  if (!cov.isApprox(cov.transpose(), 1e-9)) return InvalidInput("the initial covariance is not symmetric");
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  if (eig.eigenvalues().minCoeff() < -1e-12) return InvalidInput("the initial covariance is not positive semi-definite");
  const Eigen::Matrix3d L = eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d z(normal(rng), normal(rng), normal(rng));
    Eigen::Vector3d p = belief.mean + L * z;
    p.z() = WrapAngle(p.z());
    out->push_back(p);
  }
  return Status::Ok();
}

void WeightedPlanarEstimate(const std::vector<Eigen::Vector3d>& p, const std::vector<double>& w, Eigen::Vector3d* mean,
                            Eigen::Matrix3d* covariance) {
  double x = 0, y = 0, s = 0, c = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    x += w[i] * p[i].x();
    y += w[i] * p[i].y();
    s += w[i] * std::sin(p[i].z());
    c += w[i] * std::cos(p[i].z());
  }
  *mean = Eigen::Vector3d(x, y, std::atan2(s, c));
  covariance->setZero();
  for (size_t i = 0; i < p.size(); ++i) {
    Eigen::Vector3d d = p[i] - *mean;
    d.z() = WrapAngle(d.z());
    *covariance += w[i] * d * d.transpose();
  }
}

}  // namespace perceptbench
