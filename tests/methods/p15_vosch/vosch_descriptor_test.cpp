// p15 descriptors: bin counts, additivity, rotation invariance, Otsu thresholds (issue 5 "done when").
#include "methods/p15_vosch/vosch_descriptor.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "tests/methods/p15_vosch/p15_test_clouds.h"

namespace perceptbench::p15 {
namespace {

using testing::Cloud;

constexpr DescriptorKind kAllKinds[] = {DescriptorKind::kGrsd2, DescriptorKind::kC3Hlac, DescriptorKind::kConVosch,
                                        DescriptorKind::kVosch};

/// A random blob of occupied voxels with random colours and surface types (seeded).
VoxelizedView RandomView(uint64_t seed, int n = 400) {
  Rng rng(StreamSeed(seed, "p15_view", "voxels"));
  std::uniform_int_distribution<int> coord(-5, 5), type(1, 5);
  std::uniform_real_distribution<float> colour(0.0f, 1.0f);
  std::vector<Voxel> voxels;
  std::vector<std::array<int, 3>> seen;
  for (int k = 0; k < n; ++k) {
    const std::array<int, 3> idx = {coord(rng), coord(rng), coord(rng) / 2};
    if (std::find(seen.begin(), seen.end(), idx) != seen.end()) continue;
    seen.push_back(idx);
    Voxel v;
    v.index = idx;
    v.rgb = {colour(rng), colour(rng), colour(rng)};
    v.type = static_cast<SurfaceType>(type(rng));
    voxels.push_back(v);
  }
  return VoxelizedView::FromVoxels(0.01, std::move(voxels));
}

/// The view with every voxel index rotated by 90 degrees about `axis` (0 = x, 1 = y, 2 = z).
VoxelizedView Rotate90(const VoxelizedView& view, int axis) {
  std::vector<Voxel> voxels = view.voxels();
  for (Voxel& v : voxels) {
    const int a = (axis + 1) % 3, b = (axis + 2) % 3;
    const int ia = v.index[a], ib = v.index[b];
    v.index[a] = -ib;
    v.index[b] = ia;
  }
  return VoxelizedView::FromVoxels(view.voxel_m(), std::move(voxels));
}

void ExpectNearVectors(const std::vector<float>& a, const std::vector<float>& b, double rel, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR(a[i], b[i], rel * std::max({1.0, std::abs(double(a[i])), std::abs(double(b[i]))}))
        << what << " bin " << i;
  }
}

TEST(P15DescriptorTest, BinCountsMatchThePaper) {
  EXPECT_EQ(DescriptorBins(DescriptorKind::kGrsd2), 20);
  EXPECT_EQ(DescriptorBins(DescriptorKind::kC3Hlac), 981);
  EXPECT_EQ(kRiC3HlacBins, 117);
  EXPECT_EQ(DescriptorBins(DescriptorKind::kVosch), 137);
  EXPECT_EQ(DescriptorBins(DescriptorKind::kConVosch), 1001);
  const VoxelizedView view = RandomView(1);
  const ColorThresholds t;
  EXPECT_EQ(ComputeDescriptor(view, DescriptorKind::kGrsd2, t).size(), 20u);
  EXPECT_EQ(ComputeDescriptor(view, DescriptorKind::kC3Hlac, t).size(), 981u);
  EXPECT_EQ(ComputeDescriptor(view, DescriptorKind::kVosch, t).size(), 137u);
  EXPECT_EQ(ComputeDescriptor(view, DescriptorKind::kConVosch, t).size(), 1001u);
}

TEST(P15DescriptorTest, LayoutOfOneVoxelAndOnePair) {
  // One voxel: GRSD2 sees 26 free neighbours; q1 = f; no neighbour terms.
  Voxel a;
  a.index = {0, 0, 0};
  a.rgb = {1.0f, 0.0f, 0.5f};
  a.type = SurfaceType::kPlane;
  ColorThresholds t;
  {
    const VoxelizedView one = VoxelizedView::FromVoxels(0.01, {a});
    const std::vector<float> g = ComputeDescriptor(one, DescriptorKind::kGrsd2, t);
    EXPECT_FLOAT_EQ(g[0], 26.0f);  // bin (free, plane) is the first
    for (int i = 1; i < 20; ++i) EXPECT_EQ(g[i], 0.0f) << i;
    const std::vector<float> c = ComputeDescriptor(one, DescriptorKind::kC3Hlac, t);
    EXPECT_NEAR(c[0], 1.0, 1e-6);        // sin(pi/2 * 1)
    EXPECT_NEAR(c[1], 0.0, 1e-6);        // cos(pi/2 * 1)
    EXPECT_NEAR(c[2], 0.0, 1e-6);        // sin(0)
    EXPECT_NEAR(c[3], 1.0, 1e-6);        // cos(0)
    EXPECT_NEAR(c[4], std::sqrt(0.5), 1e-6);
    double q3 = 0.0;
    for (int i = 27; i < 495; ++i) q3 += std::abs(c[i]);
    EXPECT_EQ(q3, 0.0);
    // Binarised (threshold 127): r = 255 -> 1, g = 0 -> 0, b = 128 -> 1: [1 0 0 1 1 0].
    const float expected_bin[6] = {1, 0, 0, 1, 1, 0};
    for (int i = 0; i < 6; ++i) EXPECT_EQ(c[495 + i], expected_bin[i]) << i;
  }
  // Two voxels side by side along +x: (plane, sphere) counted once from each side.
  Voxel b = a;
  b.index = {1, 0, 0};
  b.type = SurfaceType::kSphere;
  const VoxelizedView two = VoxelizedView::FromVoxels(0.01, {a, b});
  const std::vector<float> g = ComputeDescriptor(two, DescriptorKind::kGrsd2, t);
  double total = 0.0;
  for (float v : g) total += v;
  EXPECT_EQ(total, 52.0);  // 26 neighbour cells per reference voxel
  // bins: (free,plane)=0, (free,sphere)=2; pairs i<=j over plane.. : (plane,plane)=5, (plane,cyl)=6,
  // (plane,sphere)=7.
  EXPECT_EQ(g[0], 25.0f);
  EXPECT_EQ(g[2], 25.0f);
  EXPECT_EQ(g[7], 2.0f);
}

TEST(P15DescriptorTest, HistogramsAreAdditiveOverVoxelAlignedSplits) {
  const VoxelizedView view = RandomView(2);
  ColorThresholds t;
  t.rgb = {100, 140, 90};
  for (int split = -3; split <= 3; split += 3) {
    std::vector<int> left, right;
    for (int i = 0; i < static_cast<int>(view.size()); ++i) {
      (view.voxels()[i].index[0] < split ? left : right).push_back(i);
    }
    ASSERT_FALSE(left.empty());
    ASSERT_FALSE(right.empty());
    for (DescriptorKind kind : kAllKinds) {
      const std::vector<float> whole = ComputeDescriptor(view, kind, t);
      const std::vector<float> a = ComputeDescriptor(view, kind, t, &left);
      const std::vector<float> b = ComputeDescriptor(view, kind, t, &right);
      std::vector<float> sum(whole.size());
      for (size_t i = 0; i < whole.size(); ++i) sum[i] = a[i] + b[i];
      ExpectNearVectors(whole, sum, 1e-5, DescriptorName(kind) + " split at x = " + std::to_string(split));
    }
  }
}

TEST(P15DescriptorTest, NonOverlappingSubdivisionsSumToTheWhole) {
  const VoxelizedView view = RandomView(3);
  const ColorThresholds t;
  for (DescriptorKind kind : {DescriptorKind::kGrsd2, DescriptorKind::kConVosch}) {
    const std::vector<std::vector<float>> blocks = SubdivisionDescriptors(view, kind, t, 4, 4, 1);
    ASSERT_GT(blocks.size(), 1u);
    std::vector<float> sum(DescriptorBins(kind), 0.0f);
    for (const auto& b : blocks) {
      for (size_t i = 0; i < b.size(); ++i) sum[i] += b[i];
    }
    ExpectNearVectors(ComputeDescriptor(view, kind, t), sum, 1e-5, DescriptorName(kind));
  }
}

TEST(P15DescriptorTest, PaperSubdivisionsOverlapAndCoverEveryVoxel) {
  // 7-voxel cubes stepping by 2 over an 11 x 11 x 6 extent: ceil((11 - 7) / 2) + 1 = 3 origins on x
  // and y, 1 on z; q1 of every block is counted; voxels in overlaps appear in several blocks.
  const VoxelizedView view = RandomView(4);
  const ColorThresholds t;
  const std::vector<std::vector<float>> blocks = SubdivisionDescriptors(view, DescriptorKind::kGrsd2, t, 7, 2, 1);
  EXPECT_LE(blocks.size(), 9u);
  EXPECT_GE(blocks.size(), 4u);
  double total = 0.0;
  for (const auto& b : blocks) {
    for (float v : b) total += v;
  }
  EXPECT_GT(total, 26.0 * view.size());  // overlapping: more than the whole
}

TEST(P15DescriptorTest, VoschIsInvariantTo90DegreeGridRotationsAndC3HlacIsNot) {
  const VoxelizedView view = RandomView(5);
  const ColorThresholds t;
  for (int axis = 0; axis < 3; ++axis) {
    const VoxelizedView rotated = Rotate90(view, axis);
    ExpectNearVectors(ComputeDescriptor(view, DescriptorKind::kVosch, t),
                      ComputeDescriptor(rotated, DescriptorKind::kVosch, t), 1e-5,
                      "vosch axis " + std::to_string(axis));
    const std::vector<float> a = ComputeDescriptor(view, DescriptorKind::kC3Hlac, t);
    const std::vector<float> b = ComputeDescriptor(rotated, DescriptorKind::kC3Hlac, t);
    double diff = 0.0;
    for (size_t i = 0; i < a.size(); ++i) diff += std::abs(a[i] - b[i]);
    EXPECT_GT(diff, 1.0) << "C3-HLAC unexpectedly rotation invariant about axis " << axis;
  }
}

Cloud ColouredBox(uint64_t seed) {
  // 6 x 4 x 3 cm box, colour by side (asymmetric), 2 mm spacing.
  return testing::Box(0.013, 0.073, -0.021, 0.019, 0.7013, 0.7313, 0.002,
                      [](double x, double y, double z, uint8_t* r, uint8_t* g, uint8_t* b) {
                        *r = x > 0.05 ? 220 : 30;
                        *g = y > 0.0 ? 200 : 40;
                        *b = z > 0.72 ? 180 : 60;
                      },
                      seed);
}

TEST(P15DescriptorTest, VoschOfACloudEqualsThatOfItsRotatedCloud) {
  // Rotating the cloud by 90 degrees about a coordinate axis maps every point to the rotated voxel
  // (floor(-y / s) = -floor(y / s) - 1 off the cell borders), so the voxel grid is rotated exactly;
  // normals and RSD rotate with it.
  const Cloud cloud = ColouredBox(7);
  Cloud rotated = cloud;
  for (auto& p : rotated) {
    const float y = p.y;
    p.y = p.x;
    p.x = -y;  // (x, y, z) -> (-y, x, z): 90 degrees about z
  }
  VoschFeatureParams params;
  ColorThresholds t;
  auto a = ComputeDescriptorFromSample(testing::ToSample("box", cloud), DescriptorKind::kVosch, params, t, nullptr);
  auto b = ComputeDescriptorFromSample(testing::ToSample("box_rot", rotated), DescriptorKind::kVosch, params, t, nullptr);
  ASSERT_TRUE(a.ok()) << a.status().message();
  ASSERT_TRUE(b.ok()) << b.status().message();
  ExpectNearVectors(a.value(), b.value(), 1e-4, "vosch of the rotated cloud");
  double grsd_total = 0.0;
  for (int i = 0; i < kGrsd2Bins; ++i) grsd_total += a.value()[i];
  EXPECT_GT(grsd_total, 0.0);
}

TEST(P15DescriptorTest, CloudAdditivityOverAVoxelAlignedSplit) {
  // The same object voxelised once; its two halves (x below / above a voxel border) as reference
  // sets sum to the whole for GRSD2 and C3-HLAC.
  VoschFeatureParams params;
  Result<VoxelizedView> view = VoxelizeView(testing::ToSample("box", ColouredBox(8)), params, "test", nullptr);
  ASSERT_TRUE(view.ok()) << view.status().message();
  std::vector<int> left, right;
  for (int i = 0; i < static_cast<int>(view.value().size()); ++i) {
    (view.value().voxels()[i].index[0] < 4 ? left : right).push_back(i);
  }
  ASSERT_FALSE(left.empty());
  ASSERT_FALSE(right.empty());
  const ColorThresholds t;
  for (DescriptorKind kind : {DescriptorKind::kGrsd2, DescriptorKind::kC3Hlac}) {
    const auto whole = ComputeDescriptor(view.value(), kind, t);
    const auto a = ComputeDescriptor(view.value(), kind, t, &left);
    const auto b = ComputeDescriptor(view.value(), kind, t, &right);
    std::vector<float> sum(whole.size());
    for (size_t i = 0; i < sum.size(); ++i) sum[i] = a[i] + b[i];
    ExpectNearVectors(whole, sum, 1e-5, DescriptorName(kind));
  }
}

TEST(P15DescriptorTest, SurfaceTypesOfBasicShapes) {
  // A 4 cm sphere is mostly "sphere"; the faces of a 30 cm box are mostly "plane".
  VoschFeatureParams params;
  auto count = [&](const Cloud& cloud, SurfaceType type) {
    Result<VoxelizedView> v = VoxelizeView(testing::ToSample("s", cloud), params, "test", nullptr);
    EXPECT_TRUE(v.ok()) << v.status().message();
    if (!v.ok()) return 0.0;
    int n = 0;
    for (const Voxel& x : v.value().voxels()) n += x.type == type;
    return double(n) / v.value().size();
  };
  EXPECT_GT(count(testing::Sphere(0.0, 0.0, 0.8, 0.04, 6000, testing::Uniform(200, 0, 0), 1), SurfaceType::kSphere),
            0.5);
  EXPECT_GT(count(testing::Box(0.0, 0.3, 0.0, 0.3, 0.8, 0.83, 0.003, testing::Uniform(0, 0, 200), 1),
                  SurfaceType::kPlane),
            0.5);
}

TEST(P15DescriptorTest, VoxelCellSearchAgreesWithPclKdTrees) {
  // SurfaceSearch::kVoxelCells (the default) finds the same 2 cm / 1 cm neighbourhoods as PCL's
  // NormalEstimation + RSDEstimation over k-d trees; only the covariance's rounding differs (double vs
  // float), so a voxel whose r_min / r_max sits on a type threshold may rarely change type.
  const std::vector<std::pair<std::string, Cloud>> clouds = {
      {"torus", testing::WholeShape("torus", 4000, {0.013, -0.02, 0.9}, 0.001, testing::Uniform(200, 0, 0), 3)},
      {"cube", testing::WholeShape("cube", 4000, {0.0043, 0.0071, 0.8}, 0.0005, testing::Uniform(0, 0, 200), 4)},
      {"half_cylinder", testing::HalfCylinder(0.0, 0.8, 0.033, -0.06, 0.06, 0.0015, testing::Uniform(9, 9, 9))}};
  for (const auto& [name, cloud] : clouds) {
    VoschFeatureParams cells, kdtree;
    kdtree.surface_search = SurfaceSearch::kPclKdTree;
    const Sample sample = testing::ToSample(name, cloud);
    Result<VoxelizedView> a = VoxelizeView(sample, cells, "test", nullptr);
    Result<VoxelizedView> b = VoxelizeView(sample, kdtree, "test", nullptr);
    ASSERT_TRUE(a.ok() && b.ok()) << name;
    ASSERT_EQ(a.value().size(), b.value().size()) << name;
    int same = 0;
    for (size_t i = 0; i < a.value().size(); ++i) {
      const Voxel &x = a.value().voxels()[i], &y = b.value().voxels()[i];
      ASSERT_EQ(x.index, y.index);
      EXPECT_EQ(x.rgb, y.rgb);
      same += x.type == y.type;
    }
    EXPECT_GE(same, 0.99 * a.value().size()) << name << ": " << same << " of " << a.value().size() << " types agree";
    // Hence the histograms agree to the same degree.
    const std::vector<float> da = ComputeDescriptor(a.value(), DescriptorKind::kGrsd2, ColorThresholds{});
    const std::vector<float> db = ComputeDescriptor(b.value(), DescriptorKind::kGrsd2, ColorThresholds{});
    double diff = 0, total = 0;
    for (int k = 0; k < kGrsd2Bins; ++k) {
      diff += std::abs(da[k] - db[k]);
      total += da[k];
    }
    EXPECT_LE(diff, 0.02 * total) << name;
  }
}

TEST(P15DescriptorTest, TooFewVoxelsOrPointsAreErrors) {
  VoschFeatureParams params;
  Cloud same;
  for (int i = 0; i < 200; ++i) same.push_back(testing::MakePoint(0.01, 0.02, 0.8, testing::Uniform(1, 2, 3)));
  Result<VoxelizedView> v = VoxelizeView(testing::ToSample("same", same), params, "test", nullptr);
  ASSERT_FALSE(v.ok());
  EXPECT_NE(v.status().message().find("same"), std::string::npos) << v.status().message();
  Sample null_sample;
  null_sample.id = "null";
  EXPECT_FALSE(VoxelizeView(null_sample, params, "test", nullptr).ok());
}

TEST(P15DescriptorTest, OtsuMatchesOpenCvOnABimodalDistribution) {
  Rng rng(StreamSeed(11, "otsu", "samples"));
  std::normal_distribution<double> dark(60.0, 12.0), bright(185.0, 20.0);
  for (double bright_share : {0.5, 0.2, 0.8}) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    cv::Mat values(1, 5000, CV_8UC1);
    ChannelHistogram hist{};
    for (int i = 0; i < values.cols; ++i) {
      const double v = u(rng) < bright_share ? bright(rng) : dark(rng);
      const int level = std::clamp(static_cast<int>(std::lround(v)), 0, 255);
      values.at<uint8_t>(0, i) = static_cast<uint8_t>(level);
      hist[level] += 1;
    }
    cv::Mat binary;
    const double cv_threshold = cv::threshold(values, binary, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
    const int ours = OtsuThreshold(hist);
    EXPECT_EQ(ours, static_cast<int>(cv_threshold)) << "bright share " << bright_share;
    EXPECT_GT(ours, 70);
    EXPECT_LT(ours, 175);
  }
  ChannelHistogram two_spikes{};
  two_spikes[50] = 100;
  two_spikes[200] = 100;
  EXPECT_EQ(OtsuThreshold(two_spikes), 50);  // every t in [50, 199] separates; the first wins (as OpenCV)
  EXPECT_EQ(OtsuThreshold(ChannelHistogram{}), 0);
}

TEST(P15DescriptorTest, ParamsValidationNamesTheField) {
  VoschFeatureParams p;
  EXPECT_TRUE(p.Validate().ok());
  p.voxel_m = 0.0;
  EXPECT_NE(p.Validate().message().find("voxel_m"), std::string::npos);
  p = {};
  p.surface_leaf_m = 0.05;
  EXPECT_NE(p.Validate().message().find("surface_leaf_m"), std::string::npos);
}

}  // namespace
}  // namespace perceptbench::p15
