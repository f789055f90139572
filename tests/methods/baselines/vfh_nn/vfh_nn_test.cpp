#include "methods/baselines/vfh_nn/vfh_nn.h"

#include <gtest/gtest.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <numeric>

#include "methods/api/extraction_cache.h"

namespace perceptbench {
namespace {

using nlohmann::json;

/// The camera-facing half of a sphere (radius r, centre (0, 0, z0)), sampled on an x/y grid of
/// `step` metres: what a depth camera at the origin sees of a ball.
pcl::PointCloud<pcl::PointXYZRGB> SphereCap(double r = 0.05, double z0 = 0.8, double step = 0.002) {
  pcl::PointCloud<pcl::PointXYZRGB> cloud;
  for (double x = -r; x <= r; x += step) {
    for (double y = -r; y <= r; y += step) {
      const double h = r * r - x * x - y * y;
      if (h <= 0) continue;
      pcl::PointXYZRGB p;
      p.x = float(x);
      p.y = float(y);
      p.z = float(z0 - std::sqrt(h));
      cloud.push_back(p);
    }
  }
  return cloud;
}

/// A square plane patch facing the camera, side `side` metres at depth z0, tilted by `tilt` rad.
pcl::PointCloud<pcl::PointXYZRGB> PlanePatch(double side = 0.1, double z0 = 0.8, double tilt = 0.3,
                                             double step = 0.002) {
  pcl::PointCloud<pcl::PointXYZRGB> cloud;
  for (double x = -side / 2; x <= side / 2; x += step) {
    for (double y = -side / 2; y <= side / 2; y += step) {
      pcl::PointXYZRGB p;
      p.x = float(x * std::cos(tilt));
      p.y = float(y);
      p.z = float(z0 + x * std::sin(tilt));
      cloud.push_back(p);
    }
  }
  return cloud;
}

Sample MakeSample(const std::string& id, pcl::PointCloud<pcl::PointXYZRGB> cloud) {
  Sample s;
  s.id = id;
  s.cloud = std::make_shared<const pcl::PointCloud<pcl::PointXYZRGB>>(std::move(cloud));
  return s;
}

double VfhBlockSum(const std::vector<float>& h, int begin, int end) {
  return std::accumulate(h.begin() + begin, h.begin() + end, 0.0);
}

TEST(HistogramDistanceTest, HandComputed) {
  const std::vector<float> a = {1, 2, 0, 5}, b = {3, 0, 0, 5};
  EXPECT_DOUBLE_EQ(HistogramDistance(HistogramMetric::kL1, a, b), 4.0);
  // (1-3)^2/4 + (2-0)^2/2 + (empty bin skipped) + 0/10 = 1 + 2 = 3
  EXPECT_DOUBLE_EQ(HistogramDistance(HistogramMetric::kChiSquare, a, b), 3.0);
  EXPECT_DOUBLE_EQ(HistogramDistance(HistogramMetric::kChiSquare, a, a), 0.0);
  EXPECT_DOUBLE_EQ(HistogramDistance(HistogramMetric::kChiSquare, b, a), 3.0);  // symmetric
}

TEST(HistogramDistanceTest, IntersectionZeroForEqualHistograms) {
  const std::vector<float> a = {1, 2, 0, 5};
  EXPECT_DOUBLE_EQ(HistogramDistance(HistogramMetric::kHistogramIntersection, a, a), 0.0);
  const std::vector<float> disjoint = {0, 0, 3, 0};
  EXPECT_DOUBLE_EQ(HistogramDistance(HistogramMetric::kHistogramIntersection, a, disjoint), 1.0);
}

TEST(HistogramDistanceTest, IntersectionHandComputed) {
  const std::vector<float> a = {1, 2, 0, 5}, b = {3, 0, 0, 5};
  // sum min = 1 + 0 + 0 + 5 = 6; sum a = 8, sum b = 8 + 0 = 8: 1 - 6 / 8 = 0.25 both ways.
  EXPECT_DOUBLE_EQ(HistogramDistance(HistogramMetric::kHistogramIntersection, a, b), 0.25);
  const std::vector<float> c = {2, 2, 0, 0};
  // a vs c: sum min = 1 + 2 = 3, sum a = 8 -> 0.625; c vs a: sum c = 4 -> 0.25 (normalised by the query).
  EXPECT_DOUBLE_EQ(HistogramDistance(HistogramMetric::kHistogramIntersection, a, c), 0.625);
  EXPECT_DOUBLE_EQ(HistogramDistance(HistogramMetric::kHistogramIntersection, c, a), 0.25);
  const std::vector<float> zero = {0, 0, 0, 0};
  EXPECT_DOUBLE_EQ(HistogramDistance(HistogramMetric::kHistogramIntersection, zero, zero), 0.0);
  EXPECT_DOUBLE_EQ(HistogramDistance(HistogramMetric::kHistogramIntersection, zero, a), 1.0);
}

TEST(VfhNnParamsTest, DefaultsAreValidAndDocumentedValues) {
  const VfhNnParams p;
  EXPECT_TRUE(p.Validate().ok());
  EXPECT_EQ(p.voxel_leaf_m, 0.005);
  EXPECT_EQ(p.metric, HistogramMetric::kChiSquare);
  EXPECT_TRUE(p.normalize_bins);  // PCL 1.13 defaults
  EXPECT_FALSE(p.normalize_distances);
  EXPECT_FALSE(p.fill_size_component);
}

TEST(VfhNnParamsTest, ValidateNamesTheBadField) {
  struct Case {
    json j;
    std::string prefix;
  };
  const std::vector<Case> cases = {
      {{{"voxel_leaf_m", -0.001}}, "voxel_leaf_m: must be in [0, 1]"},
      {{{"normal_radius_m", 0.0}}, "normal_radius_m: must be > voxel_leaf_m"},
      {{{"normal_radius_m", 2.0}}, "normal_radius_m: must be in [0, 1]"},
      {{{"voxel_leaf_m", 0.02}, {"normal_radius_m", 0.01}}, "normal_radius_m: must be > voxel_leaf_m (0.02)"},
      {{{"min_points", 2}}, "min_points: must be >= 3 (got 2)"},
      {{{"metric", "l2"}}, "metric: unknown value \"l2\"; valid values: l1, chi_square, histogram_intersection"},
  };
  for (const Case& c : cases) {
    Result<std::unique_ptr<ObjectClassifier>> r = VfhNnClassifier::Create(c.j);
    ASSERT_FALSE(r.ok()) << c.j.dump();
    EXPECT_EQ(r.status().message().rfind(c.prefix, 0), 0u) << c.j.dump() << " -> " << r.status().message();
  }
}

TEST(VfhNnParamsTest, JsonRoundTripOfNonDefaults) {
  const json j = {{"voxel_leaf_m", 0.0},  {"normal_radius_m", 0.01},      {"min_points", 50},
                  {"normalize_bins", false}, {"normalize_distances", true}, {"fill_size_component", true},
                  {"metric", "l1"}};
  Result<std::unique_ptr<ObjectClassifier>> r = VfhNnClassifier::Create(j);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r.value()->ParamsJson(), j);
}

TEST(ComputeVfhTest, HasPclsBinLayoutAndNormalisation) {
  StageTimes times;
  Result<std::vector<float>> h = ComputeVfh(MakeSample("sphere", SphereCap()), VfhNnParams{}, &times);
  ASSERT_TRUE(h.ok()) << h.status().message();
  ASSERT_EQ(h.value().size(), 308u);
  // normalize_bins: f1, f2, f3 each sum to 100 * n / (n - 1) (PCL divides by n - 1), the viewpoint
  // block to exactly 100; without fill_size_component the shape-distribution block stays 0.
  for (int block = 0; block < 3; ++block) EXPECT_NEAR(VfhBlockSum(h.value(), 45 * block, 45 * block + 45), 100.0, 1.0);
  EXPECT_EQ(VfhBlockSum(h.value(), 135, 180), 0.0);
  EXPECT_NEAR(VfhBlockSum(h.value(), 180, 308), 100.0, 1e-3);
  for (const char* stage : {"sanitize", "downsample", "normals", "descriptor"}) {
    EXPECT_TRUE(times.Has(stage)) << stage;
  }

  VfhNnParams with_size;
  with_size.fill_size_component = true;
  Result<std::vector<float>> hs = ComputeVfh(MakeSample("sphere", SphereCap()), with_size, nullptr);
  ASSERT_TRUE(hs.ok());
  EXPECT_NEAR(VfhBlockSum(hs.value(), 135, 180), 100.0, 1.0);
}

TEST(ComputeVfhTest, NanPaddingAndAWrongIsDenseFlagDoNotChangeTheDescriptor) {
  const pcl::PointCloud<pcl::PointXYZRGB> clean = SphereCap();
  // Organized copy with a NaN after every point, flagged dense (a lie PCL would trust).
  pcl::PointCloud<pcl::PointXYZRGB> padded(2, static_cast<uint32_t>(clean.size()));
  const float q = std::numeric_limits<float>::quiet_NaN();
  for (size_t i = 0; i < clean.size(); ++i) {
    padded[2 * i] = clean[i];
    padded[2 * i + 1].x = padded[2 * i + 1].y = padded[2 * i + 1].z = q;
  }
  padded.is_dense = true;
  Result<std::vector<float>> a = ComputeVfh(MakeSample("clean", clean), VfhNnParams{}, nullptr);
  Result<std::vector<float>> b = ComputeVfh(MakeSample("padded", padded), VfhNnParams{}, nullptr);
  ASSERT_TRUE(a.ok()) << a.status().message();
  ASSERT_TRUE(b.ok()) << b.status().message();
  EXPECT_EQ(a.value(), b.value());
}

TEST(ComputeVfhTest, TooFewPointsAfterEachStageFailWithTheStageNamed) {
  // 100 points inside one 5 mm voxel: one point after downsampling.
  pcl::PointCloud<pcl::PointXYZRGB> tiny;
  for (int i = 0; i < 100; ++i) {
    pcl::PointXYZRGB p;
    p.x = 0.0001f * (i % 10);
    p.y = 0.0001f * (i / 10);
    p.z = 0.8f;
    tiny.push_back(p);
  }
  Result<std::vector<float>> r = ComputeVfh(MakeSample("tiny", tiny), VfhNnParams{}, nullptr);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidInput);
  EXPECT_NE(r.status().message().find("pcl_vfh_nn: sample \"tiny\": empty_input"), std::string::npos)
      << r.status().message();
  EXPECT_NE(r.status().message().find("voxel"), std::string::npos) << r.status().message();

  // Points 10 cm apart: no point has a neighbour within the 1.5 cm normal radius.
  pcl::PointCloud<pcl::PointXYZRGB> sparse;
  for (int i = 0; i < 100; ++i) {
    pcl::PointXYZRGB p;
    p.x = 0.1f * (i % 10);
    p.y = 0.1f * (i / 10);
    p.z = 2.0f;
    sparse.push_back(p);
  }
  r = ComputeVfh(MakeSample("sparse", sparse), VfhNnParams{}, nullptr);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("undefined normals"), std::string::npos) << r.status().message();
}

TEST(VfhNnClassifierTest, SeparatesASphereFromAPlaneAndRanksEveryLabel) {
  Result<std::unique_ptr<ObjectClassifier>> made = VfhNnClassifier::Create(json::object());
  ASSERT_TRUE(made.ok());
  ObjectClassifier& m = *made.value();
  std::vector<LabeledSample> training;
  for (int i = 0; i < 3; ++i) {
    training.push_back({MakeSample("sphere_" + std::to_string(i), SphereCap(0.04 + 0.01 * i)), "ball"});
    training.push_back({MakeSample("plane_" + std::to_string(i), PlanePatch(0.1, 0.8, 0.2 * i)), "plane"});
  }
  ASSERT_TRUE(m.Train(training).ok());
  const ClassificationResult ball = m.Classify(MakeSample("query_ball", SphereCap(0.045, 0.9)));
  ASSERT_TRUE(ball.status.ok()) << ball.status.message();
  ASSERT_EQ(ball.ranking.size(), 2u);
  EXPECT_EQ(ball.TopLabel(), "ball");
  EXPECT_EQ(ball.ranking[0].score, -ball.ranking[0].distance);
  EXPECT_LT(ball.ranking[0].distance, ball.ranking[1].distance);
  EXPECT_EQ(ball.ranking[0].nearest_id.rfind("sphere_", 0), 0u);
  EXPECT_TRUE(ball.times.Has("search"));
  const ClassificationResult plane = m.Classify(MakeSample("query_plane", PlanePatch(0.08, 0.7, 0.1)));
  ASSERT_TRUE(plane.status.ok()) << plane.status.message();
  EXPECT_EQ(plane.TopLabel(), "plane");

  // Training errors name the sample.
  training.push_back({MakeSample("broken_view", {}), "ball"});
  const Status s = m.Train(training);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("training sample 6 of 7 (\"broken_view\", label \"ball\")"), std::string::npos)
      << s.message();
}

TEST(VfhNnClassifierTest, TakesItsDescriptorsThroughTheExtractorAndItsCache) {
  const Sample sphere = MakeSample("sphere", SphereCap());
  VfhExtractor extractor{VfhNnParams{}};
  Result<DescriptorPtr> d = extractor.Extract(sphere, nullptr);
  ASSERT_TRUE(d.ok()) << d.status().message();
  ASSERT_EQ((*d)->rows(), 1u);
  EXPECT_EQ((*d)->RowVector(0), ComputeVfh(sphere, VfhNnParams{}, nullptr).value());
  // The metric is the search's: both metrics share one cached VFH.
  VfhNnParams l1;
  l1.metric = HistogramMetric::kL1;
  EXPECT_EQ(VfhExtractor(l1).ParamsKey(), extractor.ParamsKey());
  VfhNnParams coarse;
  coarse.voxel_leaf_m = 0.01;
  coarse.normal_radius_m = 0.03;
  EXPECT_NE(VfhExtractor(coarse).ParamsKey(), extractor.ParamsKey());

  std::vector<LabeledSample> training;
  for (int i = 0; i < 3; ++i) {
    training.push_back({MakeSample("sphere_" + std::to_string(i), SphereCap(0.04 + 0.01 * i)), "ball"});
    training.push_back({MakeSample("plane_" + std::to_string(i), PlanePatch(0.1, 0.8, 0.2 * i)), "plane"});
  }
  VfhNnClassifier plain{VfhNnParams{}}, cached{VfhNnParams{}};
  auto cache = std::make_shared<ExtractionCache>();
  cached.UseExtractionCache(cache);
  ASSERT_TRUE(plain.Train(training).ok());
  ASSERT_TRUE(cached.Train(training).ok());
  ASSERT_TRUE(cached.Train(training).ok());  // retraining: all hits
  EXPECT_EQ(cache->misses(), training.size());
  EXPECT_EQ(cache->hits(), training.size());
  for (const Sample& q : {MakeSample("query_ball", SphereCap(0.045, 0.9)), MakeSample("query_plane", PlanePatch(0.08))}) {
    const ClassificationResult a = plain.Classify(q), b = cached.Classify(q);
    ASSERT_TRUE(a.status.ok() && b.status.ok());
    ASSERT_EQ(a.ranking.size(), b.ranking.size());
    for (size_t k = 0; k < a.ranking.size(); ++k) {
      EXPECT_EQ(a.ranking[k].label, b.ranking[k].label);
      EXPECT_EQ(a.ranking[k].score, b.ranking[k].score);  // bit-identical
      EXPECT_EQ(a.ranking[k].nearest_id, b.ranking[k].nearest_id);
    }
  }
}

}  // namespace
}  // namespace perceptbench
