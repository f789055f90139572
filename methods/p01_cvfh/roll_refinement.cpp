// Roll peaks refined by ICP and pruned after it (see roll_refinement.h).
#include "methods/p01_cvfh/roll_refinement.h"

#include <pcl/common/transforms.h>

#include "datasets/core/check.h"
#include "methods/p01_cvfh/crh.h"

namespace perceptbench::p01 {

using Xyz = pcl::PointCloud<pcl::PointXYZ>;

int CountInliers(const Xyz& source, const Eigen::Matrix4f& T, const SerialKdTree<pcl::PointXYZ>& tree,
                 double distance) {
  const float max_sq = static_cast<float>(distance * distance);
  const Eigen::Matrix3f R = T.topLeftCorner<3, 3>();
  const Eigen::Vector3f t = T.topRightCorner<3, 1>();
  int inliers = 0;
  for (const auto& p : source) {
    if (tree.NearestSquaredDistance(R * p.getVector3fMap() + t) <= max_sq) ++inliers;
  }
  return inliers;
}

namespace {

/// Nearest rotation (double precision) of a float ICP result.
Eigen::Isometry3d ToIsometry(const Eigen::Matrix4f& m) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  Eigen::Quaterniond q(m.topLeftCorner<3, 3>().cast<double>());
  q.normalize();
  T.linear() = q.toRotationMatrix();
  T.translation() = m.topRightCorner<3, 1>().cast<double>();
  return T;
}

}  // namespace

RefinedRoll RefineRollPeaks(const RollCandidate& candidate, const std::vector<double>& rolls,
                            const IcpTarget& scene, const IcpCriteria& criteria, double inlier_distance_m) {
  PB_CHECK(!rolls.empty()) << "RefineRollPeaks: no roll";
  PB_CHECK(candidate.view_points != nullptr && candidate.view_tree != nullptr && scene.cloud != nullptr &&
           scene.tree != nullptr)
      << "RefineRollPeaks: missing cloud or tree";
  RefinedRoll best;
  best.runs.reserve(rolls.size());
  for (size_t k = 0; k < rolls.size(); ++k) {
    const Eigen::Isometry3d T_crh = RollAlignment(candidate.scene_centroid, candidate.view_centroid, rolls[k]);
    Xyz source;
    pcl::transformPointCloud(*candidate.view_points, source, T_crh.matrix().cast<float>());
    const IcpOutcome icp = AlignIcp(source, scene, IcpEstimator::kSvdPointToPoint, criteria);
    best.runs.push_back(icp);
    // The identity when ICP does not run (max_iterations 0) or ends not finite.
    const Eigen::Matrix4f refine = icp.T_target_source.cast<float>();
    const int view_inliers = CountInliers(source, refine, *scene.tree, inlier_distance_m);
    // Observed points near the aligned view, searched in the view's own tree: the observation is moved
    // into the view's frame by the inverse alignment. (Counting the view's points instead favours large
    // views: a bigger view of another object near the observation collects more "inliers".)
    const Eigen::Matrix4f T_view_scene = (refine * T_crh.matrix().cast<float>()).inverse();
    const int inliers = CountInliers(*scene.cloud, T_view_scene, *candidate.view_tree, inlier_distance_m);
    if (inliers > best.inliers || (inliers == best.inliers && view_inliers > best.view_inliers)) {
      best.T_scene_view = ToIsometry(refine) * T_crh;
      best.roll_rad = rolls[k];
      best.peak = k;
      best.inliers = inliers;
      best.view_inliers = view_inliers;
      best.icp = icp;
    }
  }
  return best;
}

}  // namespace perceptbench::p01
