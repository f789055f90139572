// Paper p03 classifiers on a separable toy set of LIDAR-scale segments (car, pole, wall, tree):
// every alignment x residual variant of p03_template_icp, Global PCA, spin images and FPFH.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "methods/p03_lidar_templates/global_pca.h"
#include "methods/p03_lidar_templates/local_descriptors.h"
#include "methods/p03_lidar_templates/template_icp.h"
#include "methods/register_builtin.h"
#include "tests/methods/p03_lidar_templates/p03_test_shapes.h"

namespace perceptbench {
namespace {

using nlohmann::json;
using p03::Cloud;
using p03::testing::Apply;
using p03::testing::SegmentSample;
using p03::testing::YawOffset;

struct P03Shape {
  std::string label;
  Cloud cloud;  // world frame, ground at z = 0
};

std::vector<P03Shape> Shapes() {
  return {{"car", p03::testing::CarLike(0.15)},
          {"pole", p03::testing::Pole()},
          {"wall", p03::testing::Wall(0.2)},
          {"tree", p03::testing::Tree()}};
}

/// Templates: each shape at 3 yaws (0, 120, 240 deg), seen by a sensor 10 m away, with pose.
std::vector<LabeledSample> P03Training() {
  std::vector<LabeledSample> out;
  for (const P03Shape& s : Shapes()) {
    for (int k = 0; k < 3; ++k) {
      const Cloud world = Apply(s.cloud, YawOffset(k * 2 * M_PI / 3, Eigen::Vector3d(10, 0, 0)));
      const Eigen::Isometry3d T_world_sensor = YawOffset(0.0, Eigen::Vector3d(0, 0, 1.8));
      out.push_back({SegmentSample(s.label + "/train_" + std::to_string(k), world, T_world_sensor), s.label});
    }
  }
  return out;
}

/// Tests: each shape 8 deg off a template yaw, elsewhere in the world on ground at z = 0.5, seen by a
/// sensor with another pose.
std::vector<LabeledSample> Tests() {
  std::vector<LabeledSample> out;
  for (const P03Shape& s : Shapes()) {
    const Cloud world = Apply(s.cloud, YawOffset(2 * M_PI / 3 + 8 * M_PI / 180, Eigen::Vector3d(25, -6, 0.5)));
    const Eigen::Isometry3d T_world_sensor = YawOffset(0.5, Eigen::Vector3d(14, -2, 2.3));
    out.push_back({SegmentSample(s.label + "/test", world, T_world_sensor, true, 0.5), s.label});
  }
  return out;
}

std::unique_ptr<ObjectClassifier> MakeP03Classifier(const std::string& name, const json& params) {
  Registries registries;
  RegisterBuiltinMethods(registries);
  auto made = registries.classifiers.Create(name, params);
  EXPECT_TRUE(made.ok()) << made.status().message();
  return made.ok() ? std::move(made).value() : nullptr;
}

void ExpectAllCorrect(ObjectClassifier& m, const std::vector<std::string>& stages) {
  ASSERT_TRUE(m.Train(P03Training()).ok());
  for (const LabeledSample& t : Tests()) {
    const ClassificationResult r = m.Classify(t.sample);
    ASSERT_TRUE(r.status.ok()) << t.sample.id << ": " << r.status.message();
    EXPECT_EQ(r.TopLabel(), t.label) << m.Name() << " " << m.ParamsJson().dump() << " on " << t.sample.id
                                     << " (runner-up " << (r.ranking.size() > 1 ? r.ranking[1].label : "-") << ")";
    EXPECT_EQ(r.ranking.size(), 4u);
    for (const std::string& stage : stages) EXPECT_TRUE(r.times.Has(stage)) << m.Name() << " stage " << stage;
  }
}

class P03TemplateIcpVariantTest : public ::testing::TestWithParam<std::pair<std::string, std::string>> {};

TEST_P(P03TemplateIcpVariantTest, ClassifiesTheToySet) {
  const auto [alignment, residual] = GetParam();
  auto m = MakeP03Classifier("p03_template_icp", json{{"alignment", alignment}, {"residual", residual}, {"voxel_leaf_m", 0.2}});
  ASSERT_NE(m, nullptr);
  std::vector<std::string> stages = {"prealign", "score", "search"};
  if (alignment != "none") stages.push_back("icp");
  ExpectAllCorrect(*m, stages);
}

INSTANTIATE_TEST_SUITE_P(
    AllVariants, P03TemplateIcpVariantTest,
    ::testing::Values(std::make_pair("icp_3d", "eq1"), std::make_pair("icp_2_5d", "eq1"), std::make_pair("icp_2d", "eq1"),
                      std::make_pair("icp_3d", "eq2_symmetric"), std::make_pair("icp_2_5d", "eq2_symmetric"),
                      std::make_pair("icp_2d", "eq2_symmetric"), std::make_pair("none", "eq2_symmetric")),
    [](const auto& info) { return info.param.first + "_" + info.param.second; });

TEST(P03TemplateIcpTest, NearestTemplateAndResidualAreReported) {
  auto m = MakeP03Classifier("p03_template_icp", json::object());
  ASSERT_NE(m, nullptr);
  ASSERT_TRUE(m->Train(P03Training()).ok());
  const ClassificationResult r = m->Classify(Tests()[0].sample);  // the car
  ASSERT_TRUE(r.status.ok()) << r.status.message();
  EXPECT_EQ(r.ranking[0].nearest_id, "car/train_1");  // 8 deg from the 120 deg template
  EXPECT_GE(r.ranking[0].distance, 0.0);
  EXPECT_EQ(r.ranking[0].score, -r.ranking[0].distance);
}

TEST(P03TemplateIcpTest, Icp2dUsesTheGivenGroundHeight) {
  // Same test segment, ground height off by 1 m: the ICP 2D residual to the right template grows
  // (z is not optimised), while ICP 2.5D absorbs it.
  auto residual = [](const std::string& alignment, double ground) {
    auto m = MakeP03Classifier("p03_template_icp", json{{"alignment", alignment}, {"voxel_leaf_m", 0.2}});
    EXPECT_TRUE(m->Train(P03Training()).ok());
    const P03Shape car = Shapes()[0];
    const Cloud world = Apply(car.cloud, YawOffset(2 * M_PI / 3, Eigen::Vector3d(25, -6, 0.5)));
    const ClassificationResult r =
        m->Classify(SegmentSample("car", world, YawOffset(0.5, Eigen::Vector3d(14, -2, 2.3)), true, ground));
    EXPECT_TRUE(r.status.ok()) << r.status.message();
    return r.ranking.empty() ? 0.0 : r.ranking[0].distance;
  };
  const double right_2d = residual("icp_2d", 0.5);
  const double wrong_2d = residual("icp_2d", -0.5);
  const double wrong_2_5d = residual("icp_2_5d", -0.5);
  EXPECT_LT(right_2d, 0.5 * wrong_2d) << "right ground " << right_2d << ", 1 m off " << wrong_2d;
  EXPECT_LT(wrong_2_5d, 0.5 * wrong_2d) << "ICP 2.5D with the ground 1 m off " << wrong_2_5d;
}

TEST(P03GlobalPcaTest, ClassifiesTheToySet) {
  auto m = MakeP03Classifier("p03_global_pca", json::object());
  ASSERT_NE(m, nullptr);
  ExpectAllCorrect(*m, {"descriptor", "search"});
}

TEST(P03SpinImagesTest, ClassifiesTheToySetAtThePaperScale) {
  // Sec. V-B.2: 16 x 16 over 5 m, regions 30 cm apart, K = 3.
  auto m = MakeP03Classifier("p03_spin_images", json{{"support_m", 5.0}, {"keypoint_spacing_m", 0.3}});
  ASSERT_NE(m, nullptr);
  ExpectAllCorrect(*m, {"descriptor", "search"});
  auto* spin = dynamic_cast<SpinImagesClassifier*>(m.get());
  ASSERT_NE(spin, nullptr);
  auto d = spin->Describe(Tests()[0].sample);
  ASSERT_TRUE(d.ok()) << d.status().message();
  EXPECT_LE(d.value().size(), 32u);
  EXPECT_EQ(d.value()[0].size(), static_cast<size_t>(kP03SpinImageValues));
}

TEST(P03SpinImagesTest, DefaultScaleComesFromTheTrainingSet) {
  auto m = MakeP03Classifier("p03_spin_images", json::object());
  ASSERT_NE(m, nullptr);
  ExpectAllCorrect(*m, {"descriptor", "search"});
  auto* spin = dynamic_cast<SpinImagesClassifier*>(m.get());
  EXPECT_GT(spin->resolved_support_m(), 3.0);
  EXPECT_NEAR(spin->resolved_spacing_m(), spin->resolved_support_m() * 0.06, 1e-12);
}

TEST(P03FpfhTest, ClassifiesTheToySetAtThePaperScale) {
  // Sec. V-B.3: 5 m spheres on the cloud subsampled to 30 cm, K = 3.
  auto m = MakeP03Classifier("p03_fpfh", json{{"radius_m", 5.0}, {"subsample_spacing_m", 0.3}});
  ASSERT_NE(m, nullptr);
  ExpectAllCorrect(*m, {"descriptor", "search"});
}

TEST(P03SimilarityTest, SpinImageSimilarityAndHistogramIntersection) {
  const std::vector<float> a = {1, 2, 3, 4, 5, 0};
  const std::vector<float> b = {2, 4, 6, 8, 10, 7};  // perfectly correlated on the 5 shared bins
  const std::vector<float> c = {5, 4, 3, 2, 1, 0};   // anti-correlated
  EXPECT_GT(SpinImageSimilarity(a, b, 3.0), SpinImageSimilarity(a, c, 3.0));
  EXPECT_DOUBLE_EQ(SpinImageSimilarity(a, c, 3.0), -3.0 / 2.0);  // R <= 0: only the -lambda/(N-3) term
  EXPECT_EQ(SpinImageSimilarity({1, 1, 0, 0}, {1, 1, 1, 1}, 3.0), -std::numeric_limits<double>::infinity());
  EXPECT_DOUBLE_EQ(HistogramIntersection(a, b), 1 + 2 + 3 + 4 + 5 + 0);
}

}  // namespace
}  // namespace perceptbench
