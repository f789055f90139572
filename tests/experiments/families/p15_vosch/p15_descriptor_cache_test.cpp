// The p15 descriptor cache: the classifiers handed the cache rank and score exactly as the registered
// p15_*, pcl_vfh_nn and p01_*_nn classifiers without it, each cloud is voxelised once however many methods and
// retrainings use it, and a whole family run gives the same results with and without the cache (and with the methods
// trained serially or two at a time).
#include "experiments/families/p15_vosch/p15_descriptor_cache.h"

#include <gtest/gtest.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "datasets/core/atomic_file.h"
#include "datasets/core/rng.h"
#include "experiments/families/p15_vosch/p15_families.h"
#include "experiments/families/p15_vosch/p15_synthetic.h"
#include "experiments/runner/runner.h"
#include "methods/register_builtin.h"
#include "reports/report_writer.h"
#include "renderers/sensors/kinect_model.h"

namespace perceptbench::experiments::p15 {
namespace {

namespace fs = std::filesystem;

// A whole-shape cloud 1 m in front of the sensor, in one colour, with Gaussian noise.
Sample ShapeSample(const std::string& id, const std::string& shape, std::array<uint8_t, 3> rgb, double sigma_m,
                   uint64_t seed, int points = 1500) {
  auto surface = SampleShapeSurface(shape, points, StreamSeed(seed, id, "surface"));
  PB_CHECK(surface.ok());
  std::vector<Eigen::Vector3f> p = *surface;
  if (sigma_m > 0) AddIsotropicNoise(p, sigma_m, StreamSeed(seed, id, "noise"));
  Sample s;
  s.id = id;
  s.cloud = ColouredCloud(p, rgb, 1.0f);
  s.seed = seed;
  return s;
}

struct ToySet {
  std::vector<LabeledSample> training;
  std::vector<Sample> tests;
};

// 3 shapes x 2 colours, two noisy training examples per object, one noisier test each.
ToySet MakeToySet() {
  ToySet set;
  const std::vector<std::string> shapes = {"cube", "sphere", "torus"};
  const std::vector<std::pair<std::string, std::array<uint8_t, 3>>> colours = {{"red", {220, 30, 30}},
                                                                               {"blue", {30, 60, 220}}};
  for (const auto& shape : shapes) {
    for (const auto& [colour, rgb] : colours) {
      const std::string label = shape + "_" + colour;
      for (int e = 0; e < 2; ++e) {
        set.training.push_back({ShapeSample("train/" + label + "/" + std::to_string(e), shape, rgb, 0.0005 * e, 3), label});
      }
      set.tests.push_back(ShapeSample("test/" + label, shape, rgb, 0.002, 3));
    }
  }
  return set;
}

// score_tolerance: 0 (bit-identical) except for the LSM classifiers, whose cached path trains from the
// cache's per-class moments (methods/p15_vosch/lsm_moments.h: within 1e-9 of training by definition).
void ExpectSameResult(const ClassificationResult& a, const ClassificationResult& b, const std::string& what,
                      double score_tolerance = 0.0) {
  ASSERT_EQ(a.status.ok(), b.status.ok()) << what << ": " << a.status.message() << " / " << b.status.message();
  ASSERT_EQ(a.ranking.size(), b.ranking.size()) << what;
  for (size_t k = 0; k < a.ranking.size(); ++k) {
    EXPECT_EQ(a.ranking[k].label, b.ranking[k].label) << what << " rank " << k;
    if (score_tolerance == 0.0) {
      EXPECT_EQ(a.ranking[k].score, b.ranking[k].score) << what << " rank " << k;
    } else {
      EXPECT_NEAR(a.ranking[k].score, b.ranking[k].score, score_tolerance) << what << " rank " << k;
    }
    EXPECT_EQ(a.ranking[k].nearest_id, b.ranking[k].nearest_id) << what << " rank " << k;
  }
}

TEST(P15DescriptorCache, CachedClassifiersMatchTheRegisteredOnes) {
  Registries registries;
  RegisterBuiltinMethods(registries);
  const ToySet set = MakeToySet();
  auto cache = std::make_shared<DescriptorCache>();
  const std::vector<std::pair<std::string, nlohmann::json>> methods = {
      {"p15_grsd2_lsm", {{"pca_dims", 0}, {"subspace_dims", 3}}},
      {"p15_c3hlac_lsm", {{"pca_dims", 20}, {"subspace_dims", 3}}},
      {"p15_vosch_lsm", {{"pca_dims", 20}, {"subspace_dims", 3}}},
      {"p15_grsd2_svm", nlohmann::json::object()},
      {"p15_c3hlac_svm", nlohmann::json::object()},
      {"p15_convosch_svm", nlohmann::json::object()},
      {"p15_vosch_svm", nlohmann::json::object()},
      {"pcl_vfh_nn", nlohmann::json::object()},
      {"p01_cvfh_nn", nlohmann::json::object()},
      {"p01_vfh_nn", nlohmann::json::object()},
      {"p01_esf_nn", nlohmann::json::object()},
  };
  // (ConVOSCH + LSM runs the same code as C3-HLAC + LSM with 20 more bins; left out for test time: the
  // 981-bin PCA's eigendecomposition dominates.)
  for (const auto& [name, params] : methods) {
    MethodEntry entry;
    entry.name = entry.label = name;
    entry.params = params;
    auto plain = CreateDecorated(registries.classifiers, entry, nullptr);
    auto cached = CreateDecorated(registries.classifiers, entry, HandCache(cache));
    ASSERT_TRUE(plain.ok() && cached.ok()) << name;
    EXPECT_EQ((*cached)->Name(), name);
    EXPECT_EQ((*cached)->ParamsJson(), (*plain)->ParamsJson()) << name;
    const size_t hits_before = cache->hits(), misses_before = cache->misses();
    ASSERT_TRUE((*plain)->Train(set.training).ok()) << name;
    ASSERT_TRUE((*cached)->Train(set.training).ok()) << name;
    EXPECT_GT(cache->misses(), misses_before) << name << " does not use the cache";
    const bool lsm = name.size() > 4 && name.compare(name.size() - 4, 4, "_lsm") == 0;
    const double tolerance = lsm ? 1e-9 : 0.0;
    for (const Sample& t : set.tests) {
      ExpectSameResult((*plain)->Classify(t), (*cached)->Classify(t), name + " " + t.id, tolerance);
    }
    // A training subset (a leave-one-out fold) retrains from the cache and still matches.
    std::vector<LabeledSample> fold(set.training.begin() + 1, set.training.end());
    ASSERT_TRUE((*plain)->Train(fold).ok()) << name;
    ASSERT_TRUE((*cached)->Train(fold).ok()) << name;
    ExpectSameResult((*plain)->Classify(set.training.front().sample), (*cached)->Classify(set.training.front().sample),
                     name + " held out", tolerance);
    EXPECT_GT(cache->hits(), hits_before) << name << " retrained without the cache";
  }
}

TEST(P15DescriptorCache, EachCloudIsVoxelisedOnce) {
  Registries registries;
  RegisterBuiltinMethods(registries);
  const ToySet set = MakeToySet();
  auto cache = std::make_shared<DescriptorCache>();
  std::vector<MethodEntry> entries(2);
  entries[0].name = entries[0].label = "p15_vosch_lsm";
  entries[1].name = entries[1].label = "p15_vosch_svm";
  const auto features = FeatureParamsOf(entries);
  ASSERT_EQ(features.size(), 1u);  // both use the paper's feature settings
  cache->Prefetch(set.training, features, 2);
  EXPECT_EQ(cache->misses(), set.training.size());
  for (const auto& e : entries) {
    auto m = CreateDecorated(registries.classifiers, e, HandCache(cache));
    ASSERT_TRUE(m.ok());
    ASSERT_TRUE((*m)->Train(set.training).ok());
    for (const Sample& t : set.tests) EXPECT_TRUE((*m)->Classify(t).status.ok());
  }
  // Views: one per training cloud (prefetched) and one per test cloud (first classification); rows:
  // one set per training cloud and classifier kind (LSM blocks, SVM whole view); and the LSM's moments
  // store (one per run).
  EXPECT_EQ(cache->misses(), set.training.size() + set.tests.size() + 2 * set.training.size() + 1);
  EXPECT_GT(cache->hits(), 0u);
}

// Under a memory bound smaller than the rows of three threshold sets the cache evicts; what comes back
// is always what the descriptor functions compute for those thresholds.
TEST(P15DescriptorCache, TrainingRowsFollowTheThresholdsAcrossEvictions) {
  auto cache = std::make_shared<DescriptorCache>(128 * 1024);
  const Sample s = ShapeSample("rows", "torus", {200, 120, 40}, 0.001, 4);
  VoschFeatureParams f;
  auto view = perceptbench::p15::VoxelizeView(s, f, "test", nullptr);
  ASSERT_TRUE(view.ok());
  const BlockSpec blocks;
  for (int round = 0; round < 2; ++round) {
    for (int t : {60, 127, 200}) {
      ColorThresholds th;
      th.rgb = {t, t, t};
      auto rows = cache->TrainingRows(s, f, DescriptorKind::kC3Hlac, th, &blocks, "test");
      ASSERT_TRUE(rows.ok()) << rows.status().message();
      auto expected = perceptbench::p15::SubdivisionDescriptors(*view, DescriptorKind::kC3Hlac, th, blocks.block_voxels,
                                                                blocks.block_stride_voxels, blocks.min_block_voxels);
      EXPECT_EQ((*rows)->ToRows(), expected) << "thresholds " << t << ", round " << round;
      auto whole = cache->TrainingRows(s, f, DescriptorKind::kC3Hlac, th, nullptr, "test");
      ASSERT_TRUE(whole.ok());
      ASSERT_EQ((*whole)->rows(), 1u);
      EXPECT_EQ((*whole)->RowVector(0), perceptbench::p15::ComputeDescriptor(*view, DescriptorKind::kC3Hlac, th));
    }
  }
  const ExtractionCacheStats stats = cache->extraction_cache()->Stats();
  EXPECT_GT(stats.evictions, 0u);
  EXPECT_LE(stats.bytes, 128u * 1024);
}

TEST(P15DescriptorCache, AFailedViewIsReportedAsTheUncachedOne) {
  auto cache = std::make_shared<DescriptorCache>();
  Sample tiny = ShapeSample("tiny", "cube", {10, 10, 10}, 0, 1, 5);
  VoschFeatureParams f;
  auto once = cache->View(tiny, f, "p15_vosch_lsm");
  auto twice = cache->View(tiny, f, "p15_vosch_lsm");
  ASSERT_FALSE(once.ok());
  ASSERT_FALSE(twice.ok());
  EXPECT_EQ(once.status().message(), twice.status().message());
  Registries registries;
  RegisterBuiltinMethods(registries);
  MethodEntry e;
  e.name = e.label = "p15_vosch_lsm";
  auto plain = CreateDecorated(registries.classifiers, e, nullptr);
  ASSERT_TRUE(plain.ok());
  ASSERT_TRUE((*plain)->Train(MakeToySet().training).ok());
  EXPECT_EQ((*plain)->Classify(tiny).status.code(), once.status().code());
}

// A whole Table II run (tiny database) gives the same rows with and without the cache.
TEST(P15DescriptorCache, TurntableRunIsIdenticalWithAndWithoutTheCache) {
  const fs::path dir = fs::temp_directory_path() / ("pb_p15_cache_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  FamilyRegistry families;
  RegisterBuiltinFamilies(families);
  auto run = [&](bool cached) {
    const std::string id = cached ? "tt_cached" : "tt_plain";
    const std::string text = "id: " + id + R"(
title: tiny
task: p15_turntable
paper: {citation: none}
seed: 2
descriptor_cache: )" + (cached ? "true" : "false") + R"(
training_threads: )" + (cached ? "2" : "1") + R"(
database:
  procedural: {categories: [can, box], variants: 1}
  lookalikes: [{base: box_00, permutation: gbr}]
turntable: {step_deg: 90, radius_m: 0.8, width: 160, height: 120}
protocol: {leave_out: angle}
methods:
  - {name: p15_vosch_lsm, params: {pca_dims: 20, subspace_dims: 3}}
  - {name: p15_c3hlac_svm}
  - {name: pcl_vfh_nn}
  - {name: p01_cvfh_nn}
  - {name: p01_esf_nn}
)";
    const std::string path = (dir / (id + ".yaml")).string();
    EXPECT_TRUE(WriteFileAtomic(path, text).ok());
    RunOptions o;
    o.out_root = (dir / "out").string();
    o.threads = 2;
    o.progress = Progress::Mode::kQuiet;
    auto outcome = RunExperiment(path, families, o);
    EXPECT_TRUE(outcome.ok()) << outcome.status().message();
    auto report = reports::ReadExperimentDir((dir / "out" / id).string());
    EXPECT_TRUE(report.ok());
    std::map<std::string, std::string> outcomes;  // "<trial>|<method>" -> predictions
    for (const auto& r : report->rows) {
      std::string v = r.labels.count("predicted_train") ? r.labels.at("predicted_train") : "-";
      v += "/" + (r.labels.count("predicted_loo") ? r.labels.at("predicted_loo") : std::string("-"));
      outcomes[r.trial_id + "|" + r.method] = v;
    }
    return outcomes;
  };
  const auto plain = run(false);
  const auto cached = run(true);
  EXPECT_EQ(plain.size(), 12u * 5);
  EXPECT_EQ(plain, cached);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace perceptbench::experiments::p15
