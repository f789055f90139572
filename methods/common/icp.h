// Iterative closest point (Besl and McKay 1992) with one criteria struct and
// one outcome struct, shared by the papers that refine a pose by ICP: p01 (Sec.
// IV-B step 5: "an additional ICP step", PCL's point-to-point SVD ICP) and p03
// (Sec. IV-A: ICP 3D / 2.5D / 2D, Levenberg-Marquardt over a warp with 6, 4 or
// 3 degrees of freedom), and the mapping papers.
//
// Frames: the source cloud is in the source frame, the target cloud in the
// target frame; the result T_target_source maps source points into the target
// frame (metres). PCL-light header: the point cloud and kd-tree types are
// forward-declared; PCL's registration headers are in icp.cpp only.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <utility>
#include <vector>

namespace pcl {
struct PointXYZ;
template <typename PointT>
class PointCloud;
}  // namespace pcl

namespace perceptbench {

template <typename PointT>
class SerialKdTree;

/// How each ICP iteration estimates the step from the correspondences
/// (point-to-point pairs: every source point with its nearest target point).
enum class IcpEstimator {
  /// pcl::IterativeClosestPoint with its default
  /// pcl::registration::TransformationEstimationSVD
  /// (closed-form 6-DOF point-to-point, Umeyama) and
  /// DefaultConvergenceCriteria; float.
  kSvdPointToPoint,
  /// Own loop; each step a Levenberg-Marquardt solve
  /// (pcl::registration::TransformationEstimationLM,
  /// float, Eigen's MINPACK tolerances) over the warp of the variant:
  kLm6Dof,    // WarpPointRigid6D: x, y, z, roll, pitch, yaw
  kLmXyzYaw,  // x, y, z and yaw about the target's z axis; roll and pitch stay
              // 0
  kLmXyYaw,   // WarpPointRigid3D: x, y and yaw about z; z rows and columns stay
              // exactly identity
};
inline std::vector<std::pair<IcpEstimator, const char*>> EnumNames(
    IcpEstimator) {
  return {{IcpEstimator::kSvdPointToPoint, "svd_point_to_point"},
          {IcpEstimator::kLm6Dof, "lm_6dof"},
          {IcpEstimator::kLmXyzYaw, "lm_xyz_yaw"},
          {IcpEstimator::kLmXyYaw, "lm_xy_yaw"}};
}

/// When ICP stops. Every test uses the last iteration's step (the increment of
/// that iteration, not the accumulated transform) and the mean squared distance
/// (m^2) of its correspondences.
///
/// kSvdPointToPoint (PCL's DefaultConvergenceCriteria, tested after each step):
/// converged when the step translates by at most translation_epsilon_m and its
/// rotation cosine (trace - 1) / 2 is at least cos(rotation_epsilon_rad); or
/// when the correspondence MSE changed by less than 1e-12 m^2 (PCL's fixed
/// absolute test); or, when mse_relative_epsilon > 0, by less than that
/// fraction of the previous MSE. Fewer than 3 correspondences stop it.
///
/// kLm* (own loop): before each step, converged when the MSE changed by at most
/// mse_relative_epsilon x the previous MSE (0 = only an unchanged MSE); after
/// each step, converged when the step translates by less than
/// translation_epsilon_m and rotates by less than rotation_epsilon_rad (angle
/// of the axis- angle form). Fewer than max(4, DOF) correspondences stop it.
struct IcpCriteria {
  int max_iterations =
      30;  // outer iterations (correspondences re-found each time); >= 0
  double translation_epsilon_m = 1e-4;  // step translation threshold, metres
  double rotation_epsilon_rad = 1e-4;  // step rotation threshold, radians (> 0)
  double mse_relative_epsilon = 1e-3;  // relative change of the correspondence
                                       // MSE (scale-free); see above
  double max_correspondence_m =
      0.0;  // pairs farther apart are dropped, metres; 0 = keep every pair
};

/// Why ICP stopped.
enum class IcpStop {
  kConverged,     // a convergence test above passed
  kIterationCap,  // max_iterations steps without passing one (not converged;
                  // PCL's hasConverged() says true here, this says false)
  kTooFewCorrespondences,  // an iteration found too few pairs within
                           // max_correspondence_m
  kNotFinite,  // the step or the result was not finite (transform: the last
               // finite one)
};
inline std::vector<std::pair<IcpStop, const char*>> EnumNames(IcpStop) {
  return {{IcpStop::kConverged, "converged"},
          {IcpStop::kIterationCap, "iteration_cap"},
          {IcpStop::kTooFewCorrespondences, "too_few_correspondences"},
          {IcpStop::kNotFinite, "not_finite"}};
}
/// "converged", "iteration_cap", ... (the names above).
const char* IcpStopName(IcpStop stop);

/// What one ICP run gives (a value; enough to report the fraction converged and
/// the iterations used).
struct IcpOutcome {
  /// Maps source points into the target frame (metres); includes the initial
  /// guess.
  Eigen::Matrix4d T_target_source = Eigen::Matrix4d::Identity();
  int iterations = 0;      // steps applied
  bool converged = false;  // stop == kConverged
  IcpStop stop = IcpStop::kIterationCap;
  /// Mean squared distance (m^2) of the last iteration's correspondences,
  /// measured before that iteration's step; -1 when no iteration found enough
  /// pairs.
  double mse_m2 = -1.0;
};

/// The target of an alignment: the cloud and, optionally, a kd-tree over it
/// built by the caller (shared across runs; it must index exactly `cloud`).
/// Without one, AlignIcp builds a SerialKdTree per call.
struct IcpTarget {
  std::shared_ptr<const pcl::PointCloud<pcl::PointXYZ>>
      cloud;  // target frame, metres, finite
  std::shared_ptr<SerialKdTree<pcl::PointXYZ>> tree;  // over `cloud`, or null
};

/// ICP of `source` onto `target` from `T_target_source_guess` with `estimator`
/// and `criteria`. kSvdPointToPoint runs pcl::IterativeClosestPoint (float; the
/// guess is applied by PCL: a caller that needs PCL's identity-guess arithmetic
/// moves the source itself and passes the identity). max_iterations 0: the
/// guess, kIterationCap, no iteration. An empty source or target: the guess,
/// kTooFewCorrespondences. REQUIRES: target.cloud non-null,
/// criteria.max_iterations >= 0 (checked).
IcpOutcome AlignIcp(
    const pcl::PointCloud<pcl::PointXYZ>& source, const IcpTarget& target,
    IcpEstimator estimator, const IcpCriteria& criteria,
    const Eigen::Matrix4d& T_target_source_guess = Eigen::Matrix4d::Identity());

/// `cloud` mapped by the rigid transform T (4x4, metres), each point in double
/// precision and then rounded to float; dense, width = size, height 1.
std::shared_ptr<pcl::PointCloud<pcl::PointXYZ>> TransformedCloud(
    const pcl::PointCloud<pcl::PointXYZ>& cloud, const Eigen::Matrix4d& T);

}  // namespace perceptbench
