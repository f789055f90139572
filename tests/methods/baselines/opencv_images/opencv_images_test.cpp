// The OpenCV image baselines beyond the conformance suites: descriptor formats, params errors naming
// the key, retrieval with binary features and through the extraction cache, multi-scale template
// matching.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "experiments/evaluators/detection_metrics.h"
#include "methods/api/extraction_cache.h"
#include "methods/register_builtin.h"
#include "tests/methods/conformance/conformance_data.h"
#include "tests/methods/conformance/image_conformance_data.h"

namespace perceptbench {
namespace {

using nlohmann::json;

const Registries& ImageMethods() { return testing::BuiltinRegistries(); }

std::string CreateError(const Status& s) { return s.ok() ? std::string("(ok)") : s.message(); }

TEST(OpenCvLocalFeaturesTest, DescriptorFormatsAreOpenCvs) {
  const struct {
    const char* name;
    DescriptorElement element;
    int dims;
  } expected[] = {{"opencv_sift", DescriptorElement::kFloat, 128},
                  {"opencv_orb", DescriptorElement::kBinary, 32},
                  {"opencv_akaze", DescriptorElement::kBinary, 61}};
  for (const auto& e : expected) {
    auto m = ImageMethods().local_features.Create(e.name, json::object());
    ASSERT_TRUE(m.ok()) << m.status().message();
    EXPECT_EQ(m.value()->element(), e.element) << e.name;
    EXPECT_EQ(m.value()->dims(), e.dims) << e.name;
  }
}

TEST(OpenCvLocalFeaturesTest, SiftByteDescriptorsHoldTheFloatsValues) {
  auto as_float = ImageMethods().local_features.Create("opencv_sift", json::object());
  auto as_byte = ImageMethods().local_features.Create("opencv_sift", json{{"descriptor_type", "byte"}});
  ASSERT_TRUE(as_float.ok() && as_byte.ok());
  EXPECT_EQ(as_byte.value()->element(), DescriptorElement::kByte);
  EXPECT_EQ(as_byte.value()->dims(), 128);
  const Sample sample = testing::ArtworkImageSample("sift_bytes", 3, 320, 240);
  const LocalFeatureResult f = as_float.value()->Detect(sample);
  const LocalFeatureResult b = as_byte.value()->Detect(sample);
  ASSERT_TRUE(f.status.ok() && b.status.ok());
  ASSERT_GT(f.features->size(), 20u);
  ASSERT_EQ(b.features->size(), f.features->size());
  EXPECT_TRUE(b.features->float_rows.empty());
  ASSERT_EQ(b.features->binary_rows.size(), f.features->float_rows.size());
  for (size_t i = 0; i < f.features->float_rows.size(); ++i) {
    ASSERT_EQ(static_cast<float>(b.features->binary_rows[i]), f.features->float_rows[i]) << "value " << i;
  }
  EXPECT_TRUE(b.features->Validate().ok());
}

TEST(OpenCvLocalFeaturesTest, MaxFeaturesBoundsTheKeypointCount) {
  auto m = ImageMethods().local_features.Create("opencv_orb", json{{"max_features", 40}});
  ASSERT_TRUE(m.ok()) << m.status().message();
  const LocalFeatureResult r = m.value()->Detect(testing::ArtworkImageSample("a", 3, 320, 240));
  ASSERT_TRUE(r.status.ok()) << r.status.message();
  EXPECT_LE(r.features->size(), 40u);
  EXPECT_GE(r.features->size(), 30u) << "rich artwork has far more than 40 FAST corners";
}

TEST(OpenCvImageParamsTest, BadValuesAreErrorsNamingTheKey) {
  const struct {
    const MethodRegistry<LocalFeatureDetector>* features;
    const MethodRegistry<ImageRetriever>* retrievers;
    const MethodRegistry<ObjectDetector2d>* detectors;
    const char* name;
    json params;
    const char* key;
  } cases[] = {
      {&ImageMethods().local_features, nullptr, nullptr, "opencv_sift", json{{"sigma", -1.0}}, "sigma"},
      {&ImageMethods().local_features, nullptr, nullptr, "opencv_orb", json{{"scale_factor", 1.0}}, "scale_factor"},
      {&ImageMethods().local_features, nullptr, nullptr, "opencv_akaze", json{{"octaves", 0}}, "octaves"},
      {nullptr, &ImageMethods().image_retrievers, nullptr, "opencv_bf_ratio", json{{"ratio", 1.5}}, "ratio"},
      {nullptr, &ImageMethods().image_retrievers, nullptr, "opencv_bf_ratio",
       json{{"detector", {{"features", "surf"}}}}, "detector.features"},
      {nullptr, &ImageMethods().image_retrievers, nullptr, "opencv_bf_ratio",
       json{{"detector", {{"sift", {{"octave_layers", 0}}}}}}, "detector.sift.octave_layers"},
      {nullptr, &ImageMethods().image_retrievers, nullptr, "vocabulary_tree", json{{"tree", {{"depth", 0}}}},
       "tree.depth"},
      {nullptr, nullptr, &ImageMethods().detectors_2d, "opencv_template_matching", json{{"scale_max", 0.5}},
       "scale_max"},
      {nullptr, nullptr, &ImageMethods().detectors_2d, "opencv_template_matching", json{{"mode", "sad"}}, "mode"},
  };
  for (const auto& c : cases) {
    const Status s = c.features ? c.features->Create(c.name, c.params).status()
                     : c.retrievers ? c.retrievers->Create(c.name, c.params).status()
                                    : c.detectors->Create(c.name, c.params).status();
    EXPECT_FALSE(s.ok()) << c.name << " " << c.params.dump();
    EXPECT_NE(CreateError(s).find(c.key), std::string::npos) << CreateError(s);
    EXPECT_NE(CreateError(s).find(c.name), std::string::npos) << CreateError(s);
  }
}

// Five artworks as the database, each queried by a rotated, zoomed-out copy.
struct WarpedQueries {
  std::vector<LabeledSample> database, queries;
};
WarpedQueries MakeWarpedQueries() {
  WarpedQueries w;
  w.database = testing::ArtworkDatabase(5, 301, 320, 240);
  for (const LabeledSample& d : w.database) {
    Sample q = d.sample;
    q.id = d.label + "/query";
    q.rgb = testing::WarpedImage(q.rgb, {25.0, 0.8, 1.1});
    w.queries.push_back({q, d.label});
  }
  return w;
}

TEST(BfRatioRetrieverTest, BinaryFeaturesFindTheRightArtworkToo) {
  const WarpedQueries w = MakeWarpedQueries();
  for (const char* features : {"orb", "akaze"}) {
    auto m = ImageMethods().image_retrievers.Create("opencv_bf_ratio", json{{"detector", {{"features", features}}}});
    ASSERT_TRUE(m.ok()) << m.status().message();
    ASSERT_TRUE(m.value()->Train(w.database).ok());
    for (const LabeledSample& q : w.queries) {
      const RetrievalResult r = m.value()->Query(q.sample);
      ASSERT_TRUE(r.status.ok()) << r.status.message();
      EXPECT_EQ(r.TopLabel(), q.label) << features << " " << q.sample.id;
      // Not a close call: the right artwork has at least twice the ratio-test matches of the best
      // wrong one (wrong artworks share only chance matches).
      EXPECT_GE(r.ranking[0].score, 2 * r.ranking[1].score) << features << " " << q.sample.id;
    }
  }
}

// A blank query has no keypoint, so it matches nothing: neither retriever may predict a label (the
// ranking still lists every label, in label order, with_evidence 0); a real query has evidence and
// a single best label.
TEST(RetrievalRankingTest, ANoMatchQueryPredictsNoLabel) {
  const WarpedQueries w = MakeWarpedQueries();
  Sample blank = w.queries[0].sample;
  blank.id = "blank/query";
  std::fill(blank.rgb.data.begin(), blank.rgb.data.end(), uint8_t{128});
  for (const char* name : {"opencv_bf_ratio", "vocabulary_tree"}) {
    const json params = std::string(name) == "vocabulary_tree" ? json{{"tree", {{"branching", 4}, {"depth", 3}}}}
                                                              : json::object();
    auto m = ImageMethods().image_retrievers.Create(name, params);
    ASSERT_TRUE(m.ok()) << m.status().message();
    ASSERT_TRUE(m.value()->Train(w.database).ok());
    const RetrievalResult none = m.value()->Query(blank);
    ASSERT_TRUE(none.status.ok()) << none.status.message();
    EXPECT_EQ(none.with_evidence, 0u) << name;
    EXPECT_EQ(none.tied_at_top, 0u) << name;
    EXPECT_EQ(none.TopLabel(), "") << name << " predicted a label for a query without keypoints";
    EXPECT_EQ(none.ranking.size(), w.database.size()) << name;
    const RetrievalResult real = m.value()->Query(w.queries[1].sample);
    ASSERT_TRUE(real.status.ok());
    EXPECT_GE(real.with_evidence, 1u) << name;
    EXPECT_EQ(real.tied_at_top, 1u) << name;
    EXPECT_EQ(real.TopLabel(), w.queries[1].label) << name;
  }
}

TEST(BfRatioRetrieverTest, TheExtractionCacheServesTheSameFeatures) {
  const WarpedQueries w = MakeWarpedQueries();
  auto plain = ImageMethods().image_retrievers.Create("opencv_bf_ratio", json::object());
  auto cached = ImageMethods().image_retrievers.Create("opencv_bf_ratio", json::object());
  ASSERT_TRUE(plain.ok() && cached.ok());
  auto cache = std::make_shared<ExtractionCache>();
  ASSERT_TRUE(HandExtractionCache(cached.value().get(), cache));
  ASSERT_TRUE(plain.value()->Train(w.database).ok());
  ASSERT_TRUE(cached.value()->Train(w.database).ok());
  EXPECT_EQ(cache->misses(), w.database.size());
  for (int pass = 0; pass < 2; ++pass) {
    for (const LabeledSample& q : w.queries) {
      const RetrievalResult a = plain.value()->Query(q.sample);
      const RetrievalResult b = cached.value()->Query(q.sample);
      ASSERT_EQ(a.ranking.size(), b.ranking.size());
      for (size_t i = 0; i < a.ranking.size(); ++i) {
        EXPECT_EQ(a.ranking[i].label, b.ranking[i].label);
        EXPECT_EQ(a.ranking[i].score, b.ranking[i].score);
      }
    }
  }
  EXPECT_EQ(cache->misses(), w.database.size() + w.queries.size());
  EXPECT_EQ(cache->hits(), w.queries.size()) << "the second pass is served from the cache";
}

TEST(TemplateMatchingDetectorTest, ScaleStepsFindAScaledObject) {
  const LabeledSample view = testing::ArtworkDatabase(1, 401, 96, 72).front();
  // The object at 0.8 of its template size: 77 x 58 pixels at (120, 70).
  const Sample background = testing::ArtworkImageSample("background", 499, 320, 240);
  const RgbImage resized = testing::ResizedImage(view.sample.rgb, 77, 58);
  Sample scene;
  scene.id = "scene";
  scene.rgb = testing::PastedImage(background.rgb, resized, 120, 70);
  const evaluators::Box2d truth{120, 70, 197, 128};

  auto single = ImageMethods().detectors_2d.Create("opencv_template_matching", json::object());
  auto multi = ImageMethods().detectors_2d.Create(
      "opencv_template_matching", json{{"scale_min", 0.7}, {"scale_max", 1.1}, {"scale_steps", 9}});
  ASSERT_TRUE(single.ok() && multi.ok());
  ASSERT_TRUE(single.value()->Train({view}).ok());
  ASSERT_TRUE(multi.value()->Train({view}).ok());
  const DetectionResult found = multi.value()->Detect(scene);
  ASSERT_TRUE(found.status.ok()) << found.status.message();
  ASSERT_FALSE(found.detections.empty());
  const Detection2d& best = found.detections.front();
  EXPECT_GT(evaluators::IntersectionOverUnion({best.box.x_min, best.box.y_min, best.box.x_max, best.box.y_max}, truth),
            0.85);
  const DetectionResult one_scale = single.value()->Detect(scene);
  ASSERT_TRUE(one_scale.status.ok());
  const double single_best = one_scale.detections.empty() ? -1.0 : one_scale.detections.front().score;
  EXPECT_GT(best.score, single_best) << "the template at its own size fits the scaled object worse";
}

}  // namespace
}  // namespace perceptbench
