// Why C3-HLAC + LSM sits at 1/7 in our Fig. 4 run (issue 5), as tests:
//  1. For a uniformly coloured object the C3-HLAC vector is exactly the colour terms times 14 voxel
//     adjacency counts (occupied voxels N and, per displacement a_i, the occupied pairs M_i): its only
//     shape information is how the voxels touch (Eqs. 1-3).
//  2. That information is used: without noise, C3-HLAC (and ConVOSCH, VOSCH) with LSM and SVM tell
//     shapes of one colour apart (the regression test for "only colour is separated").
//  3. Gaussian noise of a few mm on 1 cm voxels thickens the surfaces and changes the adjacency counts
//     more than shapes differ, so a model trained on one noise-free example per object (Fig. 4's
//     protocol) keeps the colour but loses the shape: right colour, nearly always the same shape per
//     colour, i.e. about 1 / (number of shapes). So the collapse is a property of the descriptor
//     under the protocol, not a lost shape part. (Faces lying exactly on voxel boundaries, as when a
//     cube is centred on the grid, are split into two voxel layers by any noise, which brings the
//     collapse down to 0.5 mm.)
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <vector>

#include "methods/p15_vosch/vosch_classifier.h"
#include "methods/p15_vosch/vosch_descriptor.h"
#include "tests/methods/p15_vosch/p15_test_clouds.h"

namespace perceptbench::p15 {
namespace {

using testing::ToSample;
using testing::Uniform;
using testing::WholeShape;

// Off the 1 cm grid, so that no face of the cube lies on a voxel boundary.
constexpr std::array<double, 3> kCentre = {0.0043, -0.0027, 0.8031};

struct Colour {
  const char* name;
  uint8_t r, g, b;
};
constexpr Colour kColours[] = {{"red", 220, 40, 40}, {"blue", 40, 70, 220}};
const std::vector<std::string> kShapes = {"cube", "sphere", "cylinder", "torus"};

Sample ShapeSample(const std::string& shape, const Colour& c, double sigma_m, uint64_t seed) {
  return ToSample(shape + "_" + c.name + "_" + std::to_string(seed),
                  WholeShape(shape, 2000, kCentre, sigma_m, Uniform(c.r, c.g, c.b), seed));
}

std::vector<LabeledSample> Training(double sigma_m) {
  std::vector<LabeledSample> training;
  for (const auto& shape : kShapes) {
    for (const Colour& c : kColours) training.push_back({ShapeSample(shape, c, sigma_m, 1), shape + "_" + c.name});
  }
  return training;
}

struct Scores {
  int n = 0, right = 0, shape = 0, colour = 0;
};

/// Two fresh samplings per object at `sigma_m`, classified by `method`.
Scores Evaluate(const ObjectClassifier& method, double sigma_m) {
  Scores s;
  for (const auto& shape : kShapes) {
    for (const Colour& c : kColours) {
      for (uint64_t seed : {101, 102}) {
        const ClassificationResult r = method.Classify(ShapeSample(shape, c, sigma_m, seed));
        EXPECT_TRUE(r.status.ok()) << r.status.message();
        if (!r.status.ok() || r.ranking.empty()) continue;
        const std::string& p = r.ranking.front().label;
        const std::string truth = shape + "_" + c.name;
        s.n += 1;
        s.right += p == truth;
        s.shape += p.substr(0, p.find('_')) == shape;
        s.colour += p.substr(p.find('_') + 1) == c.name;
      }
    }
  }
  return s;
}

std::unique_ptr<ObjectClassifier> Make(DescriptorKind kind, ClassifierKind classifier) {
  auto made = classifier == ClassifierKind::kLsm ? VoschClassifier::CreateLsm(kind, nlohmann::json::object())
                                                 : VoschClassifier::CreateSvm(kind, nlohmann::json::object());
  PB_CHECK(made.ok()) << made.status().message();
  return std::move(made).value();
}

/// The 13 half-space displacements in C3-HLAC's q3 order (vosch_descriptor.cpp).
std::vector<std::array<int, 3>> HalfSpace() {
  std::vector<std::array<int, 3>> out;
  for (int dz = -1; dz <= 1; ++dz) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dz > 0 || (dz == 0 && dy > 0) || (dz == 0 && dy == 0 && dx > 0)) out.push_back({dx, dy, dz});
      }
    }
  }
  return out;
}

TEST(P15Fig4MechanismTest, C3HlacOfAUniformColourIsTheColourTimesAdjacencyCounts) {
  const Colour c = kColours[0];
  const Sample sample = ShapeSample("torus", c, 0.002, 7);
  const Result<VoxelizedView> view = VoxelizeView(sample, VoschFeatureParams{}, "test", nullptr);
  ASSERT_TRUE(view.ok()) << view.status().message();
  ColorThresholds t;
  t.rgb = {127, 127, 127};
  const std::vector<float> d = ComputeDescriptor(view.value(), DescriptorKind::kC3Hlac, t);
  ASSERT_EQ(d.size(), size_t(kC3HlacBins));

  // The 14 counts.
  const double n = double(view.value().size());
  std::vector<double> pairs;
  for (const auto& a : HalfSpace()) {
    int m = 0;
    for (const Voxel& v : view.value().voxels()) {
      m += view.value().Find(v.index[0] + a[0], v.index[1] + a[1], v.index[2] + a[2]) >= 0;
    }
    pairs.push_back(m);
  }
  // The colour terms f (Sec. IV-A) of the one colour, continuous and binarised.
  const double half_pi = 1.57079632679489661923;
  std::array<double, 6> f{}, fb{};
  const std::array<int, 3> level = {c.r, c.g, c.b};
  for (int ch = 0; ch < 3; ++ch) {
    const double x = float(level[ch] / 255.0);  // the voxel's mean colour, as VoxelizeView stores it
    f[2 * ch] = std::sin(half_pi * x);
    f[2 * ch + 1] = std::cos(half_pi * x);
    const double b = level[ch] > t.rgb[ch] ? 1.0 : 0.0;
    fb[2 * ch] = b;
    fb[2 * ch + 1] = 1.0 - b;
  }
  std::vector<double> expected;
  for (int pass = 0; pass < 2; ++pass) {
    const auto& g = pass == 0 ? f : fb;
    for (int a = 0; a < 6; ++a) expected.push_back(n * g[a]);  // q1
    for (int a = 0; a < 6; ++a) {                              // q2
      for (int b = a + 1 - (pass == 0); b < 6; ++b) {
        if (pass == 1 && b == a + 1 && a % 2 == 0) continue;  // sin*cos of one binary channel: always 0
        expected.push_back(n * g[a] * g[b]);
      }
    }
    for (double m : pairs) {  // q3(a_i) = M_i f f^T
      for (int a = 0; a < 6; ++a) {
        for (int b = 0; b < 6; ++b) expected.push_back(m * g[a] * g[b]);
      }
    }
  }
  ASSERT_EQ(expected.size(), d.size());
  for (size_t i = 0; i < d.size(); ++i) EXPECT_NEAR(d[i], expected[i], 1e-4 * std::max(1.0, expected[i])) << "bin " << i;
}

TEST(P15Fig4MechanismTest, ShapesOfOneColourAreToldApartWithoutNoise) {
  const std::vector<LabeledSample> training = Training(0.0);
  for (DescriptorKind kind : {DescriptorKind::kGrsd2, DescriptorKind::kC3Hlac, DescriptorKind::kConVosch,
                              DescriptorKind::kVosch}) {
    for (ClassifierKind classifier : {ClassifierKind::kLsm, ClassifierKind::kSvm}) {
      auto method = Make(kind, classifier);
      ASSERT_TRUE(method->Train(training).ok());
      const Scores s = Evaluate(*method, 0.0);
      ASSERT_EQ(s.n, 16);
      // Shape right in >= 12 of 16 (chance: 4 of 16): the shape part of every descriptor is used.
      EXPECT_GE(s.shape, 12) << method->Name() << ": shape right " << s.shape << " of 16";
      if (kind != DescriptorKind::kGrsd2) {
        EXPECT_EQ(s.colour, 16) << method->Name();
        EXPECT_GE(s.right, 12) << method->Name();
      }
    }
  }
}

TEST(P15Fig4MechanismTest, C3HlacKeepsTheColourButLosesTheShapeAsNoiseGrows) {
  // Fig. 4's protocol: one noise-free training example per object, noisy tests.
  auto method = Make(DescriptorKind::kC3Hlac, ClassifierKind::kLsm);
  ASSERT_TRUE(method->Train(Training(0.0)).ok());
  const Scores low = Evaluate(*method, 0.001);   // 1 mm
  const Scores high = Evaluate(*method, 0.003);  // 3 mm
  std::printf("C3-HLAC + LSM, noise-free training: shape right %d/16 at 1 mm, %d/16 at 3 mm (chance 4)\n", low.shape,
              high.shape);
  // The colour terms are untouched by position noise ...
  EXPECT_EQ(low.colour, low.n);
  EXPECT_EQ(high.colour, high.n);
  // ... while the adjacency counts, C3-HLAC's only shape information, drift with it: shape is found
  // at 1 mm and near chance at 3 mm, so the accuracy falls towards 1 / number of shapes of a colour.
  EXPECT_GE(low.shape, 12);
  EXPECT_LE(high.shape, 8);
}

}  // namespace
}  // namespace perceptbench::p15
