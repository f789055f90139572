// p15 classifiers: LSM and SVM on separable toy sets, scaling, and the registered classifiers on
// synthetic coloured shapes (colour-only differences are what GRSD2 cannot see, Sec. VI-B).
#include "methods/p15_vosch/vosch_classifier.h"

#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>
#include <random>

#include "methods/register_builtin.h"
#include "tests/methods/p15_vosch/p15_test_clouds.h"

namespace perceptbench::p15 {
namespace {

/// Three classes in R^10: class k lives (noisily) in span(e_{3k}, e_{3k+1}) with positive weights.
void SubspaceToySet(uint64_t seed, int per_class, std::vector<std::vector<float>>* rows, std::vector<int>* classes) {
  Rng rng(StreamSeed(seed, "lsm_toy", "rows"));
  std::uniform_real_distribution<double> w(0.2, 1.0), noise(0.0, 0.02);
  for (int k = 0; k < 3; ++k) {
    for (int i = 0; i < per_class; ++i) {
      std::vector<float> x(10);
      for (auto& v : x) v = static_cast<float>(noise(rng));
      x[3 * k] += static_cast<float>(w(rng));
      x[3 * k + 1] += static_cast<float>(w(rng));
      rows->push_back(x);
      classes->push_back(k);
    }
  }
}

TEST(P15LsmTest, SeparatesClassesLivingInDifferentSubspaces) {
  std::vector<std::vector<float>> rows, test_rows;
  std::vector<int> classes, test_classes;
  SubspaceToySet(1, 40, &rows, &classes);
  SubspaceToySet(2, 20, &test_rows, &test_classes);
  MinMaxScaler identity;
  identity.SetIdentity(10);
  for (int d : {0, 6}) {
    LinearSubspaceModel lsm;
    ASSERT_TRUE(lsm.Train(rows, classes, 3, identity, d, 2, 1e-12).ok());
    EXPECT_EQ(lsm.pca_dims(), d == 0 ? 10 : 6);
    for (size_t i = 0; i < test_rows.size(); ++i) {
      const std::vector<double> sims = lsm.Similarities(identity.Apply(test_rows[i]));
      const int best = int(std::max_element(sims.begin(), sims.end()) - sims.begin());
      EXPECT_EQ(best, test_classes[i]) << "d = " << d << " row " << i;
      EXPECT_GT(sims[test_classes[i]], 0.95);
      for (double s : sims) {
        EXPECT_GE(s, 0.0);
        EXPECT_LE(s, 1.0 + 1e-9);
      }
    }
  }
  // Scale invariance: ||P^T z|| / ||z|| of 10 x a vector is unchanged (why additive histograms of
  // partial objects can be matched against whole-object subspaces, Sec. V-A).
  LinearSubspaceModel lsm;
  ASSERT_TRUE(lsm.Train(rows, classes, 3, identity, 0, 2, 1e-12).ok());
  std::vector<float> big = test_rows[0];
  for (auto& v : big) v *= 10.0f;
  const auto a = lsm.Similarities(identity.Apply(test_rows[0]));
  const auto b = lsm.Similarities(identity.Apply(big));
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(a[c], b[c], 1e-9);
  // A zero vector is similar to nothing.
  for (double s : lsm.Similarities(Eigen::VectorXd::Zero(10))) EXPECT_EQ(s, 0.0);
}

TEST(P15LsmTest, SubspaceDimsAreCappedAtTheClassRank) {
  std::vector<std::vector<float>> rows = {{1, 0, 0}, {2, 0, 0}, {0, 1, 1}};
  std::vector<int> classes = {0, 0, 1};
  MinMaxScaler identity;
  identity.SetIdentity(3);
  LinearSubspaceModel lsm;
  ASSERT_TRUE(lsm.Train(rows, classes, 2, identity, 0, 3, 1e-12).ok());
  EXPECT_EQ(lsm.subspace_dims(), (std::vector<int>{1, 1}));
  EXPECT_FALSE(lsm.Train({}, {}, 1, identity, 0, 3, 1e-12).ok());
  EXPECT_FALSE(lsm.Train(rows, {0, 0, 0}, 2, identity, 0, 3, 1e-12).ok()) << "a class without vectors";
}

TEST(P15LsmTest, EigenvalueCutDropsDirectionsBelowTheDataPrecision) {
  // 2 u sqrt(bins): 2 x 2^-24 x sqrt(137) for VOSCH.
  EXPECT_NEAR(EigenvalueCutForFloatInput(137, std::ldexp(1.0, -24)), 1.39532e-6, 1e-10);
  EXPECT_EQ(EigenvalueCutForFloatInput(4, 0.0), 0.0);
  // One class: a strong direction e0 and a weak one e1 whose eigenvalue is 1e-8 of e0's (entries 1 and
  // 1e-4: autocorrelation diag(1, 1e-8) over the two rows).
  const std::vector<std::vector<float>> rows = {{1, 1e-4f, 0}, {1, -1e-4f, 0}};
  MinMaxScaler identity;
  identity.SetIdentity(3);
  LinearSubspaceModel lsm;
  ASSERT_TRUE(lsm.Train(rows, {0, 0}, 1, identity, 0, 3, 1e-12).ok());
  EXPECT_EQ(lsm.subspace_dims(), (std::vector<int>{2})) << "1e-8 > 1e-12: kept";
  ASSERT_TRUE(lsm.Train(rows, {0, 0}, 1, identity, 0, 3, EigenvalueCutForFloatInput(3, std::ldexp(1.0, -24))).ok());
  EXPECT_EQ(lsm.subspace_dims(), (std::vector<int>{1})) << "1e-8 < 2.1e-7: below the float precision";
}

TEST(P15SvmTest, SeparatesGaussianClustersAndAgreesWithLibsvm) {
  Rng rng(StreamSeed(3, "svm_toy", "rows"));
  std::normal_distribution<double> noise(0.0, 0.05);
  const double centres[4][5] = {{0.2, 0.2, 0.2, 0.2, 0.2}, {0.8, 0.2, 0.5, 0.2, 0.2}, {0.2, 0.8, 0.5, 0.8, 0.2},
                                {0.8, 0.8, 0.2, 0.5, 0.9}};
  auto make = [&](int per_class, std::vector<std::vector<float>>* rows, std::vector<int>* classes) {
    for (int k = 0; k < 4; ++k) {
      for (int i = 0; i < per_class; ++i) {
        std::vector<float> x(5);
        for (int b = 0; b < 5; ++b) x[b] = static_cast<float>(centres[k][b] + noise(rng));
        rows->push_back(x);
        classes->push_back(k);
      }
    }
  };
  std::vector<std::vector<float>> rows, test_rows;
  std::vector<int> classes, test_classes;
  make(30, &rows, &classes);
  make(15, &test_rows, &test_classes);
  MinMaxScaler scaler;
  scaler.Fit(rows);
  RbfSvmModel svm;
  RbfSvmModel::Options options;  // the paper's gamma = 2^-7, C = 128
  ASSERT_TRUE(svm.Train(rows, classes, 4, scaler, options).ok());
  for (size_t i = 0; i < test_rows.size(); ++i) {
    const Eigen::VectorXd x = scaler.Apply(test_rows[i]);
    const std::vector<double> scores = svm.Scores(x);
    const int best = int(std::max_element(scores.begin(), scores.end()) - scores.begin());
    EXPECT_EQ(best, test_classes[i]) << "row " << i;
    EXPECT_EQ(best, svm.PredictWithLibsvm(x)) << "row " << i;
    EXPECT_NEAR(scores[best], 3.0, 0.5) << "the winner takes all 3 of its pairwise votes";
  }
  // Trained to LIBSVM's tolerance: 6 binary problems, each converged in fewer iterations than the
  // 1000 of OpenCV's default cap.
  const RbfSvmModel::TrainingStats& stats = svm.stats();
  EXPECT_EQ(stats.binary_problems, 6);
  EXPECT_EQ(stats.capped_problems, 0);
  EXPECT_GT(stats.max_iterations, 0);
  EXPECT_LT(stats.max_iterations, 1000);
}

// ---- the registered classifiers on synthetic coloured shapes ----

Sample Shape(const std::string& kind, uint8_t r, uint8_t g, uint8_t b, int variant) {
  const double dx = 0.0031 * variant, dz = 0.0017 * variant;
  testing::Cloud cloud =
      kind == "ball" ? testing::Sphere(dx, 0.0, 0.8 + dz, 0.045, 2500, testing::Uniform(r, g, b), variant)
                     : testing::Box(dx, dx + 0.07, -0.03, 0.03, 0.8 + dz, 0.84 + dz, 0.0035, testing::Uniform(r, g, b),
                                    variant);
  return testing::ToSample(kind + "_" + std::to_string(r) + "/" + std::to_string(variant), std::move(cloud));
}

std::vector<LabeledSample> ColouredShapes(const std::vector<int>& variants) {
  std::vector<LabeledSample> out;
  for (int v : variants) {
    out.push_back({Shape("ball", 220, 30, 30, v), "red_ball"});
    out.push_back({Shape("ball", 30, 40, 220, v), "blue_ball"});
    out.push_back({Shape("box", 220, 30, 30, v), "red_box"});
  }
  return out;
}

class P15ClassifierTest : public ::testing::TestWithParam<std::string> {};

TEST_P(P15ClassifierTest, ColourAndShapeDescriptorsTellColouredShapesApart) {
  Registries registries;
  RegisterBuiltinMethods(registries);
  auto made = registries.classifiers.Create(GetParam(), nlohmann::json::object());
  ASSERT_TRUE(made.ok()) << made.status().message();
  auto& m = *made.value();
  ASSERT_TRUE(m.Train(ColouredShapes({0, 1, 2})).ok());
  for (const LabeledSample& t : ColouredShapes({3})) {
    const ClassificationResult r = m.Classify(t.sample);
    ASSERT_TRUE(r.status.ok()) << r.status.message();
    ASSERT_EQ(r.ranking.size(), 3u);
    EXPECT_EQ(r.TopLabel(), t.label) << GetParam() << " on " << t.sample.id;
    EXPECT_TRUE(r.times.Has("descriptor"));
    EXPECT_TRUE(r.times.Has("classify"));
  }
}

INSTANTIATE_TEST_SUITE_P(ColourDescriptors, P15ClassifierTest,
                         ::testing::Values("p15_c3hlac_lsm", "p15_convosch_lsm", "p15_vosch_lsm", "p15_c3hlac_svm",
                                           "p15_convosch_svm", "p15_vosch_svm"),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

TEST(P15ClassifierExtractorsTest, AnExtractionCacheGivesIdenticalRankingsAndScores) {
  // Views and training rows served from a cache: identical thresholds, rankings and scores; a
  // retraining computes nothing new.
  const std::vector<LabeledSample> training = ColouredShapes({0, 1});
  const std::vector<LabeledSample> tests = ColouredShapes({3});
  for (ClassifierKind classifier : {ClassifierKind::kLsm, ClassifierKind::kSvm}) {
    auto direct = classifier == ClassifierKind::kLsm ? VoschClassifier(DescriptorKind::kVosch, LsmParams{})
                                                     : VoschClassifier(DescriptorKind::kVosch, SvmParams{});
    auto cached = direct;
    auto cache = std::make_shared<ExtractionCache>();
    cached.UseExtractionCache(cache);
    ASSERT_TRUE(direct.Train(training).ok());
    ASSERT_TRUE(cached.Train(training).ok());
    // One view and one set of rows per training view (and, LSM, the run's moments store).
    const size_t store = classifier == ClassifierKind::kLsm ? 1 : 0;
    EXPECT_EQ(cache->misses(), 2 * training.size() + store);
    EXPECT_EQ(cached.color_thresholds().rgb, direct.color_thresholds().rgb);
    ASSERT_TRUE(cached.Train(training).ok());
    EXPECT_EQ(cache->misses(), 2 * training.size() + store);
    for (const auto& t : tests) {
      const ClassificationResult a = direct.Classify(t.sample);
      const ClassificationResult b = cached.Classify(t.sample);
      ASSERT_TRUE(a.status.ok() && b.status.ok());
      EXPECT_TRUE(b.times.Has("descriptor") && b.times.Has("classify"));
      ASSERT_EQ(a.ranking.size(), b.ranking.size());
      for (size_t k = 0; k < a.ranking.size(); ++k) {
        EXPECT_EQ(a.ranking[k].label, b.ranking[k].label);
        EXPECT_EQ(a.ranking[k].score, b.ranking[k].score);
      }
    }
    EXPECT_EQ(cache->misses(), 2 * training.size() + store + tests.size());
  }
}

TEST(P15ClassifierExtractorsTest, TrainingRowsAreTheSubdivisionsOrTheWholeView) {
  const LabeledSample s = ColouredShapes({0}).front();
  const VoschFeatureParams features;
  auto views = std::make_shared<const VoxelViewExtractor>(features, "test");
  auto view = views->Extract(s.sample, nullptr);
  ASSERT_TRUE(view.ok()) << view.status().message();
  EXPECT_GT(ApproxBytes(**view), (*view)->size() * sizeof(Voxel));
  ColorThresholds th;
  th.rgb = {90, 127, 200};
  const BlockSpec blocks;
  const TrainingRowsExtractor lsm(views, DescriptorKind::kC3Hlac, th, &blocks);
  const TrainingRowsExtractor svm(views, DescriptorKind::kC3Hlac, th, nullptr);
  EXPECT_NE(lsm.ParamsKey(), svm.ParamsKey());
  auto lsm_rows = lsm.Extract(s.sample, nullptr);
  auto svm_rows = svm.Extract(s.sample, nullptr);
  ASSERT_TRUE(lsm_rows.ok() && svm_rows.ok());
  EXPECT_EQ((*lsm_rows)->ToRows(), SubdivisionDescriptors(**view, DescriptorKind::kC3Hlac, th, blocks.block_voxels,
                                                          blocks.block_stride_voxels, blocks.min_block_voxels));
  ASSERT_EQ((*svm_rows)->rows(), 1u);
  EXPECT_EQ((*svm_rows)->RowVector(0), ComputeDescriptor(**view, DescriptorKind::kC3Hlac, th));
}

TEST(P15ClassifierDefaultsTest, ParamsFollowThePaperPerDescriptor) {
  EXPECT_EQ(DefaultLsmParams(DescriptorKind::kGrsd2).pca_dims, 0);
  EXPECT_EQ(DefaultLsmParams(DescriptorKind::kGrsd2).subspace_dims, 3);
  EXPECT_EQ(DefaultLsmParams(DescriptorKind::kVosch).pca_dims, 50);
  EXPECT_EQ(DefaultLsmParams(DescriptorKind::kVosch).subspace_dims, 3);
  EXPECT_EQ(DefaultSvmParams(DescriptorKind::kGrsd2).gamma, 0.5);
  EXPECT_EQ(DefaultSvmParams(DescriptorKind::kConVosch).gamma, 0.0078125);
  EXPECT_EQ(DefaultSvmParams(DescriptorKind::kVosch).cost, 128.0);
  EXPECT_EQ(DefaultLsmParams(DescriptorKind::kC3Hlac).features.voxel_m, 0.01);
  EXPECT_EQ(DefaultLsmParams(DescriptorKind::kC3Hlac).features.normal_radius_m, 0.02);
  EXPECT_EQ(DefaultLsmParams(DescriptorKind::kC3Hlac).features.rsd_radius_m, 0.01);
  Registries registries;
  RegisterBuiltinMethods(registries);
  for (const char* name : {"p15_grsd2_lsm", "p15_c3hlac_lsm", "p15_convosch_lsm", "p15_vosch_lsm", "p15_grsd2_svm",
                           "p15_c3hlac_svm", "p15_convosch_svm", "p15_vosch_svm"}) {
    EXPECT_TRUE(registries.classifiers.Has(name)) << name;
  }
  auto grsd = registries.classifiers.Create("p15_grsd2_svm", nlohmann::json{{"cost", 4.0}});
  ASSERT_TRUE(grsd.ok());
  EXPECT_EQ(grsd.value()->ParamsJson()["gamma"], 0.5);
  EXPECT_EQ(grsd.value()->ParamsJson()["cost"], 4.0);
  auto bad = registries.classifiers.Create("p15_vosch_lsm", nlohmann::json{{"features", {{"voxel_m", -1.0}}}});
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("features.voxel_m"), std::string::npos) << bad.status().message();
}

TEST(P15ClassifierDefaultsTest, OtsuThresholdsComeFromTheTrainingVoxels) {
  VoschClassifier m(DescriptorKind::kVosch, DefaultSvmParams(DescriptorKind::kVosch));
  const std::vector<LabeledSample> training = ColouredShapes({0, 1});
  ASSERT_TRUE(m.Train(training).ok());
  std::array<ChannelHistogram, 3> hist{};
  for (const LabeledSample& s : training) {
    auto v = VoxelizeView(s.sample, VoschFeatureParams{}, "test", nullptr);
    ASSERT_TRUE(v.ok());
    AccumulateColorHistogram(v.value(), &hist);
  }
  for (int c = 0; c < 3; ++c) EXPECT_EQ(m.color_thresholds().rgb[c], OtsuThreshold(hist[c])) << c;
  EXPECT_GE(m.color_thresholds().rgb[0], 30);  // separates the red (220) and blue (30) levels: 30 -> 0, 220 -> 1
  EXPECT_LT(m.color_thresholds().rgb[0], 220);
}

}  // namespace
}  // namespace perceptbench::p15
