// Roll peaks refined by ICP and pruned after it (paper p01 Sec. III-C, IV-B steps 4-6): a synthetic
// candidate whose highest roll peak is the wrong roll.
#include "methods/p01_cvfh/roll_refinement.h"

#include <gtest/gtest.h>

#include <memory>

#include "experiments/evaluators/pose_metrics.h"
#include "methods/p01_cvfh/crh.h"
#include "methods/p01_cvfh/p01_recognizer.h"
#include "tests/support/test_support.h"

namespace perceptbench::p01 {
namespace {

using test_support::kPi;
using RollXyz = pcl::PointCloud<pcl::PointXYZ>;

/// An L-shaped, curved patch 0.8 m in front of the camera (2.5 mm grid): no roll symmetry, so ICP from
/// a half-turn settles in a wrong alignment.
std::shared_ptr<RollXyz> LPatch() {
  auto cloud = std::make_shared<RollXyz>();
  for (double x = -0.06; x <= 0.06; x += 0.0025) {
    for (double y = -0.03; y <= 0.09; y += 0.0025) {
      const bool foot = y <= 0.0;
      const bool leg = x <= -0.03;
      if (!foot && !leg) continue;
      cloud->push_back(pcl::PointXYZ(x, y, 0.8 + 2.0 * x * x + 0.05 * y));
    }
  }
  cloud->width = cloud->size();
  cloud->height = 1;
  cloud->is_dense = true;
  return cloud;
}

Eigen::Vector3d Centroid(const RollXyz& cloud) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& p : cloud) c += p.getVector3fMap().cast<double>();
  return c / static_cast<double>(cloud.size());
}

/// Mean distance (metres) between the view's points mapped by T and by T_true.
double MeanPointError(const RollXyz& view, const Eigen::Isometry3d& T, const Eigen::Isometry3d& T_true) {
  double sum = 0.0;
  for (const auto& p : view) {
    const Eigen::Vector3d q = p.getVector3fMap().cast<double>();
    sum += (T * q - T_true * q).norm();
  }
  return sum / static_cast<double>(view.size());
}

TEST(P01RollRefinementTest, AWrongFirstPeakIsPrunedAfterIcp) {
  const std::shared_ptr<RollXyz> view = LPatch();
  auto view_tree = std::make_shared<SerialKdTree<pcl::PointXYZ>>();
  view_tree->setInputCloud(view);
  const Eigen::Vector3d c = Centroid(*view);
  // The observation: the view rolled by 100 degrees about the line of sight through its centroid.
  const double true_roll = 100.0 * kPi / 180.0;
  const Eigen::Isometry3d T_true = RollAlignment(c, c, true_roll);
  auto scene = std::make_shared<RollXyz>();
  scene->resize(view->size());
  for (size_t i = 0; i < view->size(); ++i) {
    (*scene)[i].getVector3fMap() = (T_true * (*view)[i].getVector3fMap().cast<double>()).cast<float>();
  }
  scene->width = scene->size();
  scene->height = 1;
  scene->is_dense = true;
  auto scene_tree = std::make_shared<SerialKdTree<pcl::PointXYZ>>();
  scene_tree->setInputCloud(scene);
  const IcpTarget target{scene, scene_tree};
  const RollCandidate candidate{view.get(), view_tree.get(), Centroid(*scene), c};
  const IcpCriteria criteria = P01IcpCriteria(P01Params());
  const double inlier_m = P01Params().inlier_distance_m;
  const double wrong_roll = true_roll + kPi;  // the half-turn, as the highest peak
  auto rotation_error_deg = [&](const Eigen::Isometry3d& T) {
    return evaluators::RotationErrorDeg(T.rotation(), T_true.rotation());
  };

  // The wrong peak alone: ICP does not recover the roll (the case is a real one).
  const RefinedRoll alone = RefineRollPeaks(candidate, {wrong_roll}, target, criteria, inlier_m);
  EXPECT_GT(rotation_error_deg(alone.T_scene_view), 30.0);
  EXPECT_GT(MeanPointError(*view, alone.T_scene_view, T_true), 0.02);

  // Both peaks, the wrong one first: the right one survives the pruning after ICP.
  const RefinedRoll best = RefineRollPeaks(candidate, {wrong_roll, true_roll + 0.1}, target, criteria, inlier_m);
  ASSERT_EQ(best.runs.size(), 2u);
  EXPECT_EQ(best.peak, 1u);
  EXPECT_DOUBLE_EQ(best.roll_rad, true_roll + 0.1);
  // Point-to-point ICP on two copies of one 2.5 mm grid settles within about a grid step of the truth.
  EXPECT_LT(rotation_error_deg(best.T_scene_view), 4.0);  // a CRH bin
  EXPECT_LT(MeanPointError(*view, best.T_scene_view, T_true), 0.003);
  EXPECT_GT(best.inliers, alone.inliers);
  EXPECT_EQ(best.inliers, static_cast<int>(scene->size()));
  EXPECT_EQ(best.icp.stop, IcpStop::kConverged);
}

}  // namespace
}  // namespace perceptbench::p01
