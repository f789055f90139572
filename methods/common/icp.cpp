// ICP (see icp.h): the PCL point-to-point SVD path and the Levenberg-Marquardt
// warp loop. The one translation unit of methods/common with PCL's registration
// headers (TransformationEstimationLM is header-only and compile-time heavy).
#include "methods/common/icp.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/icp.h>
#include <pcl/registration/transformation_estimation_lm.h>
#include <pcl/registration/warp_point_rigid.h>
#include <pcl/registration/warp_point_rigid_3d.h>
#include <pcl/registration/warp_point_rigid_6d.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "datasets/core/check.h"
#include "methods/api/serial_kdtree.h"

namespace perceptbench {
namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using Tree = SerialKdTree<pcl::PointXYZ>;
using Warp =
    pcl::registration::WarpPointRigid<pcl::PointXYZ, pcl::PointXYZ, float>;
using ConvergenceCriteria =
    pcl::registration::DefaultConvergenceCriteria<float>;

/// x, y, z, yaw warp (p03 Sec. IV-A, ICP 2.5D): parameters (tx, ty, tz, yaw);
/// roll and pitch stay 0. PCL has no 4-DOF warp; this mirrors WarpPointRigid3D
/// with the z translation added.
class WarpPointRigid4D final : public Warp {
 public:
  WarpPointRigid4D() : Warp(4) {}
  void setParam(const VectorX& p) override {
    Matrix4& T = this->transform_matrix_;
    T = Matrix4::Identity();
    const float c = std::cos(p[3]), s = std::sin(p[3]);
    T(0, 0) = c;
    T(0, 1) = -s;
    T(1, 0) = s;
    T(1, 1) = c;
    T(0, 3) = p[0];
    T(1, 3) = p[1];
    T(2, 3) = p[2];
  }
};

Warp::Ptr MakeWarp(IcpEstimator estimator) {
  switch (estimator) {
    case IcpEstimator::kLm6Dof:
      return pcl::make_shared<pcl::registration::WarpPointRigid6D<
          pcl::PointXYZ, pcl::PointXYZ, float>>();
    case IcpEstimator::kLmXyzYaw:
      return pcl::make_shared<WarpPointRigid4D>();
    case IcpEstimator::kLmXyYaw:
      return pcl::make_shared<pcl::registration::WarpPointRigid3D<
          pcl::PointXYZ, pcl::PointXYZ, float>>();
    case IcpEstimator::kSvdPointToPoint:
      break;
  }
  PB_CHECK(false) << "MakeWarp: not an LM estimator";
  return nullptr;
}

/// Rotation angle of T's rotation block (axis-angle), radians.
double RotationAngle(const Eigen::Matrix4d& T) {
  const double c =
      std::clamp((T.topLeftCorner<3, 3>().trace() - 1.0) / 2.0, -1.0, 1.0);
  return std::acos(c);
}

/// pcl::IterativeClosestPoint with read access to the steps taken and the last
/// correspondences.
class InspectableIcp final
    : public pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> {
 public:
  int Iterations() const { return nr_iterations_; }
  const pcl::Correspondences& LastCorrespondences() const {
    return *correspondences_;
  }
};

IcpStop StopOf(ConvergenceCriteria::ConvergenceState state) {
  switch (state) {
    case ConvergenceCriteria::CONVERGENCE_CRITERIA_TRANSFORM:
    case ConvergenceCriteria::CONVERGENCE_CRITERIA_ABS_MSE:
    case ConvergenceCriteria::CONVERGENCE_CRITERIA_REL_MSE:
      return IcpStop::kConverged;
    case ConvergenceCriteria::CONVERGENCE_CRITERIA_NO_CORRESPONDENCES:
      return IcpStop::kTooFewCorrespondences;
    default:  // CONVERGENCE_CRITERIA_ITERATIONS, _FAILURE_AFTER_MAX_ITERATIONS
      return IcpStop::kIterationCap;
  }
}

double MeanSquaredDistance(const pcl::Correspondences& pairs) {
  double sum = 0.0;
  for (const auto& pair : pairs)
    sum += pair.distance;  // squared distances, m^2
  return sum / static_cast<double>(pairs.size());
}

/// kSvdPointToPoint: pcl::IterativeClosestPoint set from `criteria` (see
/// IcpCriteria for PCL's tests).
IcpOutcome AlignSvd(const Cloud& source, const IcpTarget& target,
                    const std::shared_ptr<Tree>& tree,
                    const IcpCriteria& criteria, const Eigen::Matrix4d& guess) {
  InspectableIcp icp;
  // PCL holds the source only during align(): a non-owning pointer (aliasing an
  // empty owner).
  icp.setInputSource(
      std::shared_ptr<const Cloud>(std::shared_ptr<const Cloud>(), &source));
  icp.setInputTarget(target.cloud);
  icp.setSearchMethodTarget(tree, /*force_no_recompute=*/true);
  icp.setMaximumIterations(criteria.max_iterations);
  if (criteria.max_correspondence_m > 0.0)
    icp.setMaxCorrespondenceDistance(criteria.max_correspondence_m);
  // DefaultConvergenceCriteria compares the squared step translation and the
  // step's rotation cosine.
  icp.setTransformationEpsilon(criteria.translation_epsilon_m *
                               criteria.translation_epsilon_m);
  icp.setTransformationRotationEpsilon(std::cos(criteria.rotation_epsilon_rad));
  if (criteria.mse_relative_epsilon > 0.0)
    icp.setEuclideanFitnessEpsilon(criteria.mse_relative_epsilon);
  Cloud aligned;
  icp.align(aligned, guess.cast<float>());
  IcpOutcome out;
  out.iterations = icp.Iterations();
  out.stop = StopOf(icp.getConvergeCriteria()->getConvergenceState());
  if (out.stop != IcpStop::kTooFewCorrespondences)
    out.mse_m2 = MeanSquaredDistance(icp.LastCorrespondences());
  const Eigen::Matrix4f T = icp.getFinalTransformation();
  if (T.allFinite()) {
    out.T_target_source = T.cast<double>();
  } else {
    out.T_target_source = guess;
    out.stop = IcpStop::kNotFinite;
  }
  return out;
}

/// Every point of `moved` with its nearest target point, kept when within
/// max_sq (m^2).
void FindPairs(const Cloud& moved, const Tree& tree, double max_sq,
               pcl::Correspondences* pairs) {
  pairs->clear();
  for (size_t i = 0; i < moved.size(); ++i) {
    int j = 0;
    float sq = 0.0f;
    if (!tree.Nearest(moved[i].getVector3fMap(), &j, &sq)) continue;
    if (sq <= max_sq) pairs->emplace_back(static_cast<int>(i), j, sq);
  }
}

/// kLm*: the own loop (see IcpCriteria for its tests).
IcpOutcome AlignLm(const Cloud& source, const IcpTarget& target,
                   const Tree& tree, IcpEstimator estimator,
                   const IcpCriteria& criteria, const Eigen::Matrix4d& guess) {
  const Warp::Ptr warp = MakeWarp(estimator);
  const size_t min_pairs =
      std::max<size_t>(4, static_cast<size_t>(warp->getDimension()));
  const double max_sq =
      criteria.max_correspondence_m > 0.0
          ? criteria.max_correspondence_m * criteria.max_correspondence_m
          : std::numeric_limits<double>::infinity();
  IcpOutcome out;
  Eigen::Matrix4d T = guess;
  double previous_mse = -1.0;
  pcl::Correspondences pairs;
  pairs.reserve(source.size());
  for (int it = 0; it < criteria.max_iterations; ++it) {
    const std::shared_ptr<Cloud> moved = TransformedCloud(source, T);
    FindPairs(*moved, tree, max_sq, &pairs);
    if (pairs.size() < min_pairs) {
      out.stop = IcpStop::kTooFewCorrespondences;
      out.mse_m2 = -1.0;
      break;
    }
    const double mse = MeanSquaredDistance(pairs);
    out.mse_m2 = mse;
    if (previous_mse >= 0.0 &&
        std::abs(previous_mse - mse) <=
            criteria.mse_relative_epsilon * previous_mse) {
      out.stop =
          IcpStop::kConverged;  // the previous step no longer changed the fit
      break;
    }
    previous_mse = mse;
    // The estimator keeps pointers to the clouds during the solve: one object
    // per step (thread safety).
    pcl::registration::TransformationEstimationLM<pcl::PointXYZ, pcl::PointXYZ,
                                                  float>
        lm;
    lm.setWarpFunction(warp);
    Eigen::Matrix4f delta_f = Eigen::Matrix4f::Identity();
    lm.estimateRigidTransformation(*moved, *target.cloud, pairs, delta_f);
    const Eigen::Matrix4d delta = delta_f.cast<double>();
    if (!delta.allFinite()) {
      out.stop = IcpStop::kNotFinite;
      break;
    }
    T = delta * T;
    out.iterations = it + 1;
    if (delta.block<3, 1>(0, 3).norm() < criteria.translation_epsilon_m &&
        RotationAngle(delta) < criteria.rotation_epsilon_rad) {
      out.stop = IcpStop::kConverged;
      break;
    }
  }
  out.T_target_source = T;
  return out;
}

}  // namespace

const char* IcpStopName(IcpStop stop) {
  for (const auto& [value, name] : EnumNames(stop)) {
    if (value == stop) return name;
  }
  return "unknown";
}

IcpOutcome AlignIcp(const Cloud& source, const IcpTarget& target,
                    IcpEstimator estimator, const IcpCriteria& criteria,
                    const Eigen::Matrix4d& T_target_source_guess) {
  PB_CHECK(target.cloud != nullptr) << "AlignIcp: null target cloud";
  PB_CHECK(criteria.max_iterations >= 0) << "AlignIcp: negative max_iterations";
  IcpOutcome out;
  out.T_target_source = T_target_source_guess;
  if (criteria.max_iterations == 0)
    return out;  // no step: the guess, stopped by the cap
  if (source.empty() || target.cloud->empty()) {
    out.stop = IcpStop::kTooFewCorrespondences;
    return out;
  }
  std::shared_ptr<Tree> tree = target.tree;
  if (tree == nullptr) {
    tree = std::make_shared<Tree>();
    tree->setInputCloud(target.cloud);
  }
  out = estimator == IcpEstimator::kSvdPointToPoint
            ? AlignSvd(source, target, tree, criteria, T_target_source_guess)
            : AlignLm(source, target, *tree, estimator, criteria,
                      T_target_source_guess);
  out.converged = out.stop == IcpStop::kConverged;
  return out;
}

std::shared_ptr<Cloud> TransformedCloud(const Cloud& cloud,
                                        const Eigen::Matrix4d& T) {
  auto out = pcl::make_shared<Cloud>();
  out->resize(cloud.size());
  for (size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector4d p(cloud[i].x, cloud[i].y, cloud[i].z, 1.0);
    const Eigen::Vector4d q = T * p;
    (*out)[i] =
        pcl::PointXYZ(static_cast<float>(q.x()), static_cast<float>(q.y()),
                      static_cast<float>(q.z()));
  }
  out->width = static_cast<uint32_t>(out->size());
  out->height = 1;
  out->is_dense = true;
  return out;
}

}  // namespace perceptbench
