// Template alignment of paper p03, Sec. IV-A (pre-alignment + ICP with 6, 4, 3 or 0 DOF) and the shape
// metrics of Sec. IV-B (Eq. 1 ICP residual, Eq. 2 symmetric point-count-normalised residual).
// PCL-light header: the ICP itself is methods/common/icp.h (LM over 6 / 4 / 3-DOF warps).
#pragma once

#include <Eigen/Core>

#include <utility>
#include <vector>

#include "methods/common/icp.h"
#include "methods/p03_lidar_templates/segment.h"

namespace perceptbench::p03 {

/// Alignment variants of Sec. IV-A (names as they appear in params and CSVs).
enum class Alignment {
  kNone,    // "none": both clouds shifted to their mean, no ICP ("no ICP" column of Tables IV / XI)
  kIcp3d,   // "icp_3d": shifted to their mean, 6-DOF ICP
  kIcp2_5d, // "icp_2_5d": shifted to their mean, 4-DOF ICP (x, y, z, yaw)
  kIcp2d,   // "icp_2d": x, y of the centre of mass to 0 and z so the ground height is 0, 3-DOF ICP
            // (x, y, yaw); z is never changed
};
inline std::vector<std::pair<Alignment, const char*>> EnumNames(Alignment) {
  return {{Alignment::kNone, "none"},
          {Alignment::kIcp3d, "icp_3d"},
          {Alignment::kIcp2_5d, "icp_2_5d"},
          {Alignment::kIcp2d, "icp_2d"}};
}

/// Shape metric of Sec. IV-B.
enum class Residual {
  kEq1,           // "eq1": sum over test points of the distance to the nearest template point
  kEq2Symmetric,  // "eq2_symmetric": mean test->template distance + mean template->test distance
};
inline std::vector<std::pair<Residual, const char*>> EnumNames(Residual) {
  return {{Residual::kEq1, "eq1"}, {Residual::kEq2Symmetric, "eq2_symmetric"}};
}

/// The translation (metres) that pre-aligns `cloud` for `alignment`: minus its centroid, except
/// for kIcp2d: (-mean x, -mean y, -ground_z_m). Sec. IV-A.
Eigen::Vector3d PrealignOffset(const Cloud& cloud, double ground_z_m, Alignment alignment);
/// `cloud` translated by `offset` (metres).
Cloud::Ptr Translated(const Cloud& cloud, const Eigen::Vector3d& offset);

/// ICP settings the paper leaves open (Sec. IV-A lists selection / matching / weighting / rejection /
/// error metric / minimisation, but no iteration count or convergence test). The criteria's defaults
/// are p03's (30 iterations, 0.1 mm / 1e-4 rad steps, 1e-3 relative MSE, every pair kept: the paper's
/// "rejection: none").
struct IcpSettings {
  IcpCriteria criteria;
  std::vector<double> initial_yaws_rad = {0.0};  // starts (rotation about z); the lowest objective wins
};

/// What one alignment gives.
struct AlignmentOutcome {
  /// Maps the (pre-aligned) test cloud onto the (pre-aligned) template, metres.
  Eigen::Matrix4d T_template_test = Eigen::Matrix4d::Identity();
  /// The ICP objective at T: sum over test points of the squared nearest-template distance (m^2).
  double objective = 0.0;
  int iterations = 0;  // outer iterations of the winning start
  bool converged = false;
  IcpStop stop = IcpStop::kConverged;  // why the winning start stopped (kNone: kConverged)
};

/// ICP of `test` onto `tmpl` with the DOF of `alignment` (kNone: identity, no iterations), once per
/// initial yaw: AlignIcp (methods/common/icp.h) with point-to-point nearest neighbours (L2), no
/// weighting, each increment solved by Levenberg-Marquardt (float, Eigen's MINPACK tolerances
/// sqrt(float eps); the outer loop refines) over the warp of the variant: 6 DOF (icp_3d, kLm6Dof),
/// x, y, z, yaw (icp_2_5d, kLmXyzYaw), x, y, yaw (icp_2d, kLmXyYaw: rows/columns of z stay exactly
/// identity). The paper's minimiser is numpy/scipy leastsq, i.e. MINPACK LM as Eigen's. Both clouds
/// are already pre-aligned.
/// REQUIRES: test non-empty (checked).
AlignmentOutcome AlignToTemplate(const Cloud& test, const PointIndex& tmpl, Alignment alignment,
                                 const IcpSettings& settings);

/// Sum over points p of `from` of ||T p - nearest(T p, to)|| (squared when `squared`), divided by
/// the number of points of `from` when `normalise`. Metres (m^2 when squared).
double OneWayResidual(const Cloud& from, const Eigen::Matrix4d& T, const PointIndex& to, bool squared,
                      bool normalise);

/// Eq. 1 (Sec. IV-B.1): sum_i ||P_i^test - P_nearest^template|| for the test cloud mapped by T. No
/// 1/N_test factor (as printed; it would not change a nearest-template decision).
double IcpResidualEq1(const Cloud& test, const Eigen::Matrix4d& T_template_test, const PointIndex& tmpl,
                      bool squared);
/// Eq. 2 (Sec. IV-B.2): (1/N_test) sum ||T P^test - nearest template|| + (1/N_template) sum
/// ||P^template - nearest T P^test||. Symmetric: swapping the clouds (and inverting T) gives the
/// same value.
double SymmetricResidualEq2(const Cloud& test, const PointIndex& test_index, const Eigen::Matrix4d& T_template_test,
                            const PointIndex& tmpl, bool squared);

}  // namespace perceptbench::p03
