#include "experiments/evaluators/pose_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "experiments/evaluators/nearest_neighbor.h"

namespace perceptbench::evaluators {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = 3.14159265358979323846;
constexpr double kRigidTolerance = 1e-6;

Eigen::Vector2d Project(const CameraIntrinsics& K, const Eigen::Vector3d& p) {
  return {K.fx * p.x() / p.z() + K.cx, K.fy * p.y() / p.z() + K.cy};
}

// A method may return a non-finite pose; every point-based error is then NaN (and the NN index, which
// requires finite points, is never built from it).
bool Finite(const Pose& a, const Pose& b) { return a.matrix().allFinite() && b.matrix().allFinite(); }

const SymmetryTransforms& IdentityOnly() {
  static const SymmetryTransforms* const kIdentity = new SymmetryTransforms{Eigen::Isometry3d::Identity()};
  return *kIdentity;
}

}  // namespace

Result<SymmetryTransforms> SymmetryTransformations(const std::vector<Symmetry>& symmetries,
                                                   double max_sym_disc_step) {
  if (!std::isfinite(max_sym_disc_step) || max_sym_disc_step <= 0.0) {
    return InvalidInput("SymmetryTransformations: max_sym_disc_step = " + std::to_string(max_sym_disc_step) +
                        " must be > 0");
  }
  SymmetryTransforms discrete{Eigen::Isometry3d::Identity()};
  SymmetryTransforms continuous;
  for (size_t k = 0; k < symmetries.size(); ++k) {
    const Symmetry& sym = symmetries[k];
    const std::string where = "SymmetryTransformations: symmetries[" + std::to_string(k) + "]";
    if (sym.kind == Symmetry::Kind::kDiscrete) {
      const Eigen::Matrix4d& m = sym.transform;
      const Eigen::Matrix3d R = m.topLeftCorner<3, 3>();
      if (!m.allFinite() || !(R.transpose() * R).isApprox(Eigen::Matrix3d::Identity(), kRigidTolerance) ||
          std::abs(R.determinant() - 1.0) > kRigidTolerance) {
        return InvalidInput(where + ": discrete transform is not a rigid motion");
      }
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.linear() = R;
      T.translation() = m.topRightCorner<3, 1>();
      discrete.push_back(T);
    } else {
      if (!sym.axis.allFinite() || sym.axis.norm() == 0.0 || !sym.offset.allFinite()) {
        return InvalidInput(where + ": continuous symmetry needs a finite non-zero axis and a finite offset");
      }
      // (pi * diameter) / (max_sym_disc_step * diameter) = number of steps, as in bop misc.py.
      const int steps = static_cast<int>(std::ceil(kPi / max_sym_disc_step));
      const double step = 2.0 * kPi / steps;
      const Eigen::Vector3d axis = sym.axis.normalized();
      for (int i = 0; i < steps; ++i) {
        Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
        T.linear() = Eigen::AngleAxisd(i * step, axis).toRotationMatrix();
        T.translation() = sym.offset - T.linear() * sym.offset;
        continuous.push_back(T);
      }
    }
  }
  if (continuous.empty()) return discrete;
  SymmetryTransforms all;
  all.reserve(discrete.size() * continuous.size());
  for (const Eigen::Isometry3d& d : discrete) {
    for (const Eigen::Isometry3d& c : continuous) all.push_back(c * d);  // R_c R_d, R_c t_d + t_c
  }
  return all;
}

double RotationErrorDeg(const Eigen::Matrix3d& R_est, const Eigen::Matrix3d& R_gt) {
  const double cos_angle = std::clamp(0.5 * ((R_est.transpose() * R_gt).trace() - 1.0), -1.0, 1.0);
  return std::acos(cos_angle) * 180.0 / kPi;
}

double RotationErrorDeg(const Pose& T_est, const Pose& T_gt) { return RotationErrorDeg(T_est.linear(), T_gt.linear()); }

double TranslationError(const Eigen::Vector3d& t_est, const Eigen::Vector3d& t_gt) { return (t_gt - t_est).norm(); }

double TranslationError(const Pose& T_est, const Pose& T_gt) {
  return TranslationError(Eigen::Vector3d(T_est.translation()), Eigen::Vector3d(T_gt.translation()));
}

double Add(const Pose& T_est, const Pose& T_gt, const ModelPoints& points) {
  if (points.empty() || !Finite(T_est, T_gt)) return kNaN;
  double sum = 0.0;
  for (const Eigen::Vector3d& x : points) sum += (T_est * x - T_gt * x).norm();
  return sum / static_cast<double>(points.size());
}

double Adi(const Pose& T_est, const Pose& T_gt, const ModelPoints& points) {
  if (points.empty() || !Finite(T_est, T_gt)) return kNaN;
  ModelPoints est_points;
  est_points.reserve(points.size());
  for (const Eigen::Vector3d& x : points) {
    est_points.push_back(T_est * x);
    if (!est_points.back().allFinite()) return kNaN;  // non-finite model point
  }
  const NearestNeighborIndex index(est_points);
  double sum = 0.0;
  for (const Eigen::Vector3d& x : points) sum += index.NearestDistance(T_gt * x);
  return sum / static_cast<double>(points.size());
}

double Mssd(const Pose& T_est, const Pose& T_gt, const ModelPoints& points, const SymmetryTransforms& syms) {
  if (points.empty() || !Finite(T_est, T_gt)) return kNaN;
  const SymmetryTransforms& s = syms.empty() ? IdentityOnly() : syms;
  ModelPoints est_points;
  est_points.reserve(points.size());
  for (const Eigen::Vector3d& x : points) est_points.push_back(T_est * x);
  double best = std::numeric_limits<double>::infinity();
  for (const Eigen::Isometry3d& S : s) {
    const Eigen::Isometry3d T_gt_sym = T_gt * S;
    double worst_sq = 0.0;
    for (size_t i = 0; i < points.size(); ++i) {
      worst_sq = std::max(worst_sq, (est_points[i] - T_gt_sym * points[i]).squaredNorm());
      if (worst_sq >= best * best) break;  // this S cannot beat the best one so far (exact pruning)
    }
    best = std::min(best, std::sqrt(worst_sq));
  }
  return best;
}

double Mspd(const Pose& T_est, const Pose& T_gt, const CameraIntrinsics& K, const ModelPoints& points,
            const SymmetryTransforms& syms) {
  if (points.empty() || !Finite(T_est, T_gt)) return kNaN;
  const SymmetryTransforms& s = syms.empty() ? IdentityOnly() : syms;
  std::vector<Eigen::Vector2d> est_proj;
  est_proj.reserve(points.size());
  for (const Eigen::Vector3d& x : points) est_proj.push_back(Project(K, T_est * x));
  double best = std::numeric_limits<double>::infinity();
  for (const Eigen::Isometry3d& S : s) {
    const Eigen::Isometry3d T_gt_sym = T_gt * S;
    double worst = 0.0;
    for (size_t i = 0; i < points.size(); ++i) {
      const double d = (est_proj[i] - Project(K, T_gt_sym * points[i])).norm();
      if (std::isnan(d)) {
        worst = d;
        break;
      }
      worst = std::max(worst, d);
      if (worst >= best) break;  // exact pruning, as in Mssd
    }
    if (std::isnan(worst)) return kNaN;
    best = std::min(best, worst);
  }
  return best;
}

double ProjectionError(const Pose& T_est, const Pose& T_gt, const CameraIntrinsics& K, const ModelPoints& points) {
  if (points.empty() || !Finite(T_est, T_gt)) return kNaN;
  double sum = 0.0;
  for (const Eigen::Vector3d& x : points) sum += (Project(K, T_est * x) - Project(K, T_gt * x)).norm();
  return sum / static_cast<double>(points.size());
}

}  // namespace perceptbench::evaluators
