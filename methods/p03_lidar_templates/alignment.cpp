// Sec. IV-A/B of paper p03: pre-alignment, ICP with Levenberg-Marquardt increments over 6/4/3-DOF warps,
// and the Eq. 1 / Eq. 2 residuals. The only p03 translation unit with PCL's registration headers
// (TransformationEstimationLM is header-only: compile-time heavy, so keep it here).
#include "methods/p03_lidar_templates/alignment.h"

#include <pcl/registration/transformation_estimation_lm.h>
#include <pcl/registration/warp_point_rigid.h>
#include <pcl/registration/warp_point_rigid_3d.h>
#include <pcl/registration/warp_point_rigid_6d.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "datasets/core/check.h"

namespace perceptbench::p03 {
namespace {

using Warp = pcl::registration::WarpPointRigid<pcl::PointXYZ, pcl::PointXYZ, float>;

/// ICP 2.5D warp (Sec. IV-A): parameters (tx, ty, tz, yaw); roll and pitch stay 0. PCL has no 4-DOF
/// warp; this mirrors WarpPointRigid3D with the z translation added.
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

Warp::Ptr MakeWarp(Alignment alignment) {
  switch (alignment) {
    case Alignment::kIcp3d:
      return pcl::make_shared<pcl::registration::WarpPointRigid6D<pcl::PointXYZ, pcl::PointXYZ, float>>();
    case Alignment::kIcp2_5d:
      return pcl::make_shared<WarpPointRigid4D>();
    case Alignment::kIcp2d:
      return pcl::make_shared<pcl::registration::WarpPointRigid3D<pcl::PointXYZ, pcl::PointXYZ, float>>();
    case Alignment::kNone:
      break;
  }
  return nullptr;
}

Eigen::Matrix4d YawMatrix(double yaw_rad) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

double RotationAngle(const Eigen::Matrix4d& T) {
  const double c = std::clamp((T.topLeftCorner<3, 3>().trace() - 1.0) / 2.0, -1.0, 1.0);
  return std::acos(c);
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
  return Transformed(cloud, T);
}

Cloud::Ptr Transformed(const Cloud& cloud, const Eigen::Matrix4d& T) {
  auto out = pcl::make_shared<Cloud>();
  out->resize(cloud.size());
  for (size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector4d p(cloud[i].x, cloud[i].y, cloud[i].z, 1.0);
    const Eigen::Vector4d q = T * p;
    (*out)[i] = pcl::PointXYZ(static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(q.z()));
  }
  out->width = static_cast<uint32_t>(out->size());
  out->height = 1;
  out->is_dense = true;
  return out;
}

AlignmentOutcome AlignToTemplate(const Cloud& test, const PointIndex& tmpl, Alignment alignment,
                                 const IcpSettings& settings) {
  PB_CHECK(!test.empty()) << "AlignToTemplate: empty test cloud";
  AlignmentOutcome best;
  const Warp::Ptr warp = MakeWarp(alignment);
  if (warp == nullptr) {  // "no ICP": the pre-alignment is the alignment
    best.objective = OneWayResidual(test, best.T_template_test, tmpl, /*squared=*/true, /*normalise=*/false);
    best.converged = true;
    return best;
  }
  const size_t min_pairs = std::max<size_t>(4, static_cast<size_t>(warp->getDimension()));
  const double max_sq = settings.max_correspondence_m > 0.0
                            ? settings.max_correspondence_m * settings.max_correspondence_m
                            : std::numeric_limits<double>::infinity();
  best.objective = std::numeric_limits<double>::infinity();
  const std::vector<double> starts = settings.initial_yaws_rad.empty() ? std::vector<double>{0.0}
                                                                        : settings.initial_yaws_rad;
  pcl::Correspondences pairs;
  pairs.reserve(test.size());
  for (const double yaw : starts) {
    Eigen::Matrix4d T = YawMatrix(yaw);
    AlignmentOutcome outcome;
    double previous_mse = -1.0;
    for (int it = 0; it < settings.max_iterations; ++it) {
      const Cloud::Ptr moved = Transformed(test, T);
      pairs.clear();
      for (size_t i = 0; i < moved->size(); ++i) {
        const auto& p = (*moved)[i];
        int j = 0;
        float sq = 0.0f;
        tmpl.Nearest(p.x, p.y, p.z, &j, &sq);
        if (sq <= max_sq) pairs.emplace_back(static_cast<int>(i), j, sq);
      }
      if (pairs.size() < min_pairs) break;
      double mse = 0.0;
      for (const auto& pair : pairs) mse += pair.distance;
      mse /= static_cast<double>(pairs.size());
      if (previous_mse >= 0.0 && std::abs(previous_mse - mse) <= settings.mse_relative_epsilon * previous_mse) {
        outcome.converged = true;  // the previous update no longer changed the fit
        break;
      }
      previous_mse = mse;
      // The estimator keeps pointers to the clouds during the solve: one object per call (thread safety).
      pcl::registration::TransformationEstimationLM<pcl::PointXYZ, pcl::PointXYZ, float> lm;
      lm.setWarpFunction(warp);
      Eigen::Matrix4f delta_f = Eigen::Matrix4f::Identity();
      lm.estimateRigidTransformation(*moved, tmpl.cloud(), pairs, delta_f);
      const Eigen::Matrix4d delta = delta_f.cast<double>();
      if (!delta.allFinite()) break;
      T = delta * T;
      outcome.iterations = it + 1;
      if (delta.block<3, 1>(0, 3).norm() < settings.translation_epsilon_m &&
          RotationAngle(delta) < settings.rotation_epsilon_rad) {
        outcome.converged = true;
        break;
      }
    }
    outcome.T_template_test = T;
    outcome.objective = OneWayResidual(test, T, tmpl, /*squared=*/true, /*normalise=*/false);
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
