// p01's settings that the paper does not give, checked against their criteria on the validation views
// (p01_validation_views.h; never the test scenes, never Table I):
//   - ICP budget (icp_iterations, icp_max_correspondence_m): the ICP runs of recognition on the
//     validation views stop by the step test (converged), not by the cap, in >= 99 % of runs;
//   - normal_radius_m: the radius of the sweep whose estimated normals have the smallest mean angular
//     error against the renderer's true camera-frame normals on the noisy validation views.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "methods/api/oriented_cloud.h"
#include "methods/api/serial_kdtree.h"
#include "methods/p01_cvfh/p01_recognizer.h"
#include "renderers/views/organized_cloud.h"
#include "tests/methods/p01_cvfh/p01_validation_views.h"
#include "tests/support/test_support.h"

namespace perceptbench::p01 {
namespace {

using test_support::kPi;

// Validation views per model: 3 x 6 models = 18 recognitions of N = 10 candidates, each with up to
// 5 roll peaks, so a few hundred ICP runs per method.
constexpr int kIcpViewsPerModel = 3;
// Normal sweep: 4 views per model, radii 10 to 40 mm in 5 mm steps (the voxel size).
constexpr int kNormalViewsPerModel = 4;
constexpr double kRadiusStepM = 0.005;

const testing::P01ValidationSet& ValidationSet(int views_per_model) {
  const auto& set = testing::P01ValidationViews(views_per_model);
  PB_CHECK(set.ok()) << set.status().message();
  return set.value();
}

int IntAttribute(const Hypothesis& h, const char* key) { return std::stoi(h.attributes.at(key)); }

TEST(P01SettingsValidationTest, DefaultIcpBudgetConvergesOnValidationViews) {
  const testing::P01ValidationSet& set = ValidationSet(kIcpViewsPerModel);
  for (P01Descriptor descriptor : {P01Descriptor::kCvfh, P01Descriptor::kVfh263}) {
    P01Params params;
    params.descriptor = descriptor;
    P01Recognizer recognizer(params);
    ASSERT_TRUE(recognizer.Train(set.training).ok());
    long runs = 0, converged = 0, iterations = 0, too_few = 0;
    for (const testing::P01ValidationView& v : set.views) {
      const RecognitionResult r = recognizer.Recognize(v.sample);
      ASSERT_TRUE(r.status.ok()) << v.sample.id << ": " << r.status.message();
      for (const Hypothesis& h : r.hypotheses) {
        runs += IntAttribute(h, "icp_runs");
        converged += IntAttribute(h, "icp_runs_converged");
        iterations += IntAttribute(h, "icp_runs_iterations");
        too_few += h.attributes.at("icp_stop") == "too_few_correspondences";
      }
    }
    ASSERT_GT(runs, 0);
    const double fraction = static_cast<double>(converged) / static_cast<double>(runs);
    std::printf("[p01 icp validation] %s: %ld of %ld ICP runs converged (%.4f), mean %.1f iterations, cap %d, "
                "max correspondence %.3f m; %ld kept runs too few correspondences\n",
                P01MethodName(descriptor), converged, runs, fraction, static_cast<double>(iterations) / runs,
                params.icp_iterations, params.icp_max_correspondence_m, too_few);
    EXPECT_GE(fraction, 0.99) << P01MethodName(descriptor);
  }
}

/// Sum of the angles (degrees) between the estimated normals of `v` at `radius_m` and the true normal of the
/// closest noise-free rendered point; `points` is increased by the number of points compared.
double SumNormalErrorDeg(const testing::P01ValidationView& v, double radius_m, long* points) {
  OrientedCloudOptions options;
  options.voxel_leaf_m = P01Params().voxel_leaf_m;
  options.normal_radius_m = radius_m;
  const auto oriented = MakeOrientedCloud(v.sample, "p01_normal_validation", options, nullptr);
  PB_CHECK(oriented.ok()) << oriented.status().message();
  auto clean = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  std::vector<Eigen::Vector3f> truth;
  const pcl::PointCloud<pcl::PointXYZRGB> organized = ToOrganizedCloud(v.clean);
  for (size_t i = 0; i < organized.size(); ++i) {
    const auto& p = organized[i];
    if (!std::isfinite(p.z)) continue;
    const int u = static_cast<int>(i % organized.width), row = static_cast<int>(i / organized.width);
    const Eigen::Vector3f n(v.clean.normals.at(u, row, 0), v.clean.normals.at(u, row, 1), v.clean.normals.at(u, row, 2));
    if (!(n.norm() > 0.5f)) continue;
    clean->push_back(pcl::PointXYZ(p.x, p.y, p.z));
    truth.push_back(n.normalized());
  }
  PB_CHECK(!clean->empty()) << v.sample.id;
  SerialKdTree<pcl::PointXYZ> tree;
  tree.setInputCloud(clean);
  double sum = 0.0;
  for (const auto& p : *oriented.value()) {
    int j = -1;
    float sq = 0.0f;
    if (!tree.Nearest(p.getVector3fMap(), &j, &sq)) continue;
    const double c = std::abs(static_cast<double>(p.getNormalVector3fMap().normalized().dot(truth[j])));
    sum += std::acos(std::min(1.0, c)) * 180.0 / kPi;
    ++*points;
  }
  return sum;
}

TEST(P01SettingsValidationTest, DefaultNormalRadiusMinimisesTheNormalErrorOnValidationViews) {
  const testing::P01ValidationSet& set = ValidationSet(kNormalViewsPerModel);
  double best_radius = 0.0, best_error = std::numeric_limits<double>::infinity();
  for (double radius = 0.010; radius <= 0.040 + 1e-9; radius += kRadiusStepM) {
    double sum = 0.0;
    long points = 0;
    for (const testing::P01ValidationView& v : set.views) sum += SumNormalErrorDeg(v, radius, &points);
    ASSERT_GT(points, 0);
    const double mean = sum / static_cast<double>(points);
    std::printf("[p01 normal validation] radius %.3f m: mean angular error %.3f deg over %ld points\n", radius, mean,
                points);
    if (mean < best_error) {
      best_error = mean;
      best_radius = radius;
    }
  }
  EXPECT_LE(std::abs(P01Params().normal_radius_m - best_radius), kRadiusStepM + 1e-9)
      << "the sweep's minimum is at " << best_radius << " m";
}

}  // namespace
}  // namespace perceptbench::p01
