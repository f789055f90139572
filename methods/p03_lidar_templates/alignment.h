// Template alignment of paper p03, Sec. IV-A (pre-alignment + ICP with 6, 4, 3 or 0 DOF) and the shape
// metrics of Sec. IV-B (Eq. 1 ICP residual, Eq. 2 symmetric point-count-normalised residual).
// PCL-light header: the registration code (pcl::registration::TransformationEstimationLM with
// WarpPointRigid6D / a 4-DOF warp / WarpPointRigid3D) is in alignment.cpp.
#pragma once

#include <Eigen/Core>

#include <utility>
#include <vector>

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
/// `cloud` mapped by the rigid transform T (4x4, metres).
Cloud::Ptr Transformed(const Cloud& cloud, const Eigen::Matrix4d& T);

/// ICP settings the paper leaves open (Sec. IV-A lists selection / matching / weighting / rejection /
/// error metric / minimisation, but no iteration count or convergence test).
struct IcpSettings {
  int max_iterations = 30;              // outer ICP iterations (nearest neighbours re-found each time)
  double translation_epsilon_m = 1e-4;  // converged when an iteration moves less than this ...
  double rotation_epsilon_rad = 1e-4;   // ... and rotates less than this
  double mse_relative_epsilon = 1e-3;   // ... or the mean squared pair distance changed by less than
                                        // this fraction since the previous iteration (scale-free)
  double max_correspondence_m = 0.0;    // 0 = keep every pair (paper: "rejection: none")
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
};

/// ICP of `test` onto `tmpl` with the DOF of `alignment` (kNone: identity, no iterations). Point-to-
/// point nearest neighbours (L2), no weighting; each iteration's increment is solved by
/// Levenberg-Marquardt (pcl::registration::TransformationEstimationLM, float, i.e. Eigen's MINPACK
/// tolerances sqrt(float eps); the outer loop refines) over the
/// warp of the variant: WarpPointRigid6D (icp_3d), a 4-parameter x, y, z, yaw warp (icp_2_5d),
/// WarpPointRigid3D (icp_2d: tx, ty, yaw; rows/columns of z stay exactly identity). The paper's
/// minimiser is numpy/scipy leastsq, i.e. MINPACK LM as Eigen's. Both clouds are already pre-aligned.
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
