// Sec. IV-A/B of paper p03: pre-alignment, ICP with Levenberg-Marquardt increments over 6/4/3-DOF warps
// (AlignIcp, methods/common/icp.h), and the Eq. 1 / Eq. 2 residuals.
#include "methods/p03_lidar_templates/alignment.h"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include "datasets/core/check.h"

namespace perceptbench::p03 {
namespace {

/// The common ICP estimator of an alignment variant (Sec. IV-A).
IcpEstimator EstimatorOf(Alignment alignment) {
  switch (alignment) {
    case Alignment::kIcp3d:
      return IcpEstimator::kLm6Dof;
    case Alignment::kIcp2_5d:
      return IcpEstimator::kLmXyzYaw;
    case Alignment::kIcp2d:
    case Alignment::kNone:  // not aligned by ICP (AlignToTemplate returns before)
      break;
  }
  return IcpEstimator::kLmXyYaw;
}

Eigen::Matrix4d YawMatrix(double yaw_rad) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

}  // namespace

Eigen::Vector3d PrealignOffset(const Cloud& cloud, double ground_z_m, Alignment alignment) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& p : cloud) sum += Eigen::Vector3d(p.x, p.y, p.z);
  const Eigen::Vector3d mean = cloud.empty() ? sum : Eigen::Vector3d(sum / static_cast<double>(cloud.size()));
  if (alignment == Alignment::kIcp2d) return Eigen::Vector3d(-mean.x(), -mean.y(), -ground_z_m);
  return -mean;
}

Cloud::Ptr Translated(const Cloud& cloud, const Eigen::Vector3d& offset) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.block<3, 1>(0, 3) = offset;
  return TransformedCloud(cloud, T);
}

AlignmentOutcome AlignToTemplate(const Cloud& test, const PointIndex& tmpl, Alignment alignment,
                                 const IcpSettings& settings) {
  PB_CHECK(!test.empty()) << "AlignToTemplate: empty test cloud";
  AlignmentOutcome best;
  if (alignment == Alignment::kNone) {  // "no ICP": the pre-alignment is the alignment
    best.objective = OneWayResidual(test, best.T_template_test, tmpl, /*squared=*/true, /*normalise=*/false);
    best.converged = true;
    return best;
  }
  best.objective = std::numeric_limits<double>::infinity();
  const std::vector<double> starts = settings.initial_yaws_rad.empty() ? std::vector<double>{0.0}
                                                                        : settings.initial_yaws_rad;
  const IcpTarget target = tmpl.icp_target();
  for (const double yaw : starts) {
    const IcpOutcome icp = AlignIcp(test, target, EstimatorOf(alignment), settings.criteria, YawMatrix(yaw));
    AlignmentOutcome outcome;
    outcome.T_template_test = icp.T_target_source;
    outcome.iterations = icp.iterations;
    outcome.converged = icp.converged;
    outcome.stop = icp.stop;
    outcome.objective = OneWayResidual(test, icp.T_target_source, tmpl, /*squared=*/true, /*normalise=*/false);
    if (outcome.objective < best.objective) best = outcome;
  }
  return best;
}

double OneWayResidual(const Cloud& from, const Eigen::Matrix4d& T, const PointIndex& to, bool squared,
                      bool normalise) {
  if (from.empty()) return 0.0;
  const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
  const Eigen::Vector3d t = T.block<3, 1>(0, 3);
  double sum = 0.0;
  for (const auto& p : from) {
    const Eigen::Vector3d q = R * Eigen::Vector3d(p.x, p.y, p.z) + t;
    int j = 0;
    float sq = 0.0f;
    to.Nearest(static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(q.z()), &j, &sq);
    // The exact distance to the found neighbour, in double (the tree's float distance is only used
    // to find it).
    const auto& n = to.cloud()[j];
    const double d2 = (q - Eigen::Vector3d(n.x, n.y, n.z)).squaredNorm();
    sum += squared ? d2 : std::sqrt(d2);
  }
  return normalise ? sum / static_cast<double>(from.size()) : sum;
}

double IcpResidualEq1(const Cloud& test, const Eigen::Matrix4d& T_template_test, const PointIndex& tmpl,
                      bool squared) {
  return OneWayResidual(test, T_template_test, tmpl, squared, /*normalise=*/false);
}

double SymmetricResidualEq2(const Cloud& test, const PointIndex& test_index, const Eigen::Matrix4d& T_template_test,
                            const PointIndex& tmpl, bool squared) {
  Eigen::Matrix4d T_test_template = Eigen::Matrix4d::Identity();
  T_test_template.topLeftCorner<3, 3>() = T_template_test.topLeftCorner<3, 3>().transpose();
  T_test_template.block<3, 1>(0, 3) =
      -T_template_test.topLeftCorner<3, 3>().transpose() * T_template_test.block<3, 1>(0, 3);
  return OneWayResidual(test, T_template_test, tmpl, squared, /*normalise=*/true) +
         OneWayResidual(tmpl.cloud(), T_test_template, test_index, squared, /*normalise=*/true);
}

}  // namespace perceptbench::p03
