// methods/p07_odufinder/odufinder.h on seeded label artwork (tests/methods/conformance): a cluster
// that matches a database image raises that image's fused total; the unknown flag is exactly "best
// total below the threshold" (and a query without keypoints is unknown); documents added after
// training keep the tree and update the idf to ln(N / N_w) of all documents; bad params name their key.
#include "methods/p07_odufinder/odufinder.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "methods/register_builtin.h"
#include "tests/methods/conformance/conformance_data.h"
#include "tests/methods/conformance/image_conformance_data.h"

namespace perceptbench::p07 {
namespace {

using nlohmann::json;

std::unique_ptr<OduFinder> MakeOdu(const json& params = json::object()) {
  Result<std::unique_ptr<ImageRetriever>> m = OduFinder::Create(params);
  EXPECT_TRUE(m.ok()) << m.status().message();
  return std::unique_ptr<OduFinder>(static_cast<OduFinder*>(m.ok() ? m.value().release() : nullptr));
}

// A mid-grey 640 x 480 image with each artwork of `parts` (at 0.75 scale) pasted side by side.
Sample OduScene(const std::vector<const LabeledSample*>& parts, const std::string& id) {
  RgbImage canvas(640, 480, 3);
  std::fill(canvas.data.begin(), canvas.data.end(), uint8_t{128});
  int x = 20;
  for (const LabeledSample* p : parts) {
    canvas = testing::PastedImage(canvas, testing::ResizedImage(p->sample.rgb, 240, 180), x, 150);
    x += 320;
  }
  Sample s;
  s.id = id;
  s.rgb = canvas;
  return s;
}

double OduLabelScore(const RetrievalResult& r, const std::string& label) {
  for (const LabelScore& s : r.ranking) {
    if (s.label == label) return s.score;
  }
  return -1;
}

// With one vote per query (each cluster names only its best image) a scene of artwork B gives A
// (nearly) nothing; adding A's artwork adds clusters whose best image is A, so A's total rises to
// the level of B's and both lead the ranking. With the default 10 votes A and B still lead.
TEST(OduFinderTest, ClusterMatchingImageRaisesItsTotal) {
  const std::vector<LabeledSample> db = testing::ArtworkDatabase(6, 401, 320, 240);
  const Sample b_alone = OduScene({&db[1]}, "b_alone"), b_and_a = OduScene({&db[1], &db[0]}, "b_and_a");
  auto one_vote = MakeOdu({{"votes_per_query", 1}});
  ASSERT_TRUE(one_vote->Train(db).ok());
  const OduQueryDetail alone = one_vote->QueryDetailed(b_alone);
  const OduQueryDetail both = one_vote->QueryDetailed(b_and_a);
  ASSERT_TRUE(alone.result.status.ok() && both.result.status.ok()) << both.result.status.message();
  EXPECT_EQ(alone.result.TopLabel(), db[1].label);
  EXPECT_GE(both.clusters_queried, 2) << "both artworks give clusters of >= 30 keypoints";
  const double a_alone = std::max(0.0, OduLabelScore(alone.result, db[0].label));
  const double a_both = OduLabelScore(both.result, db[0].label);
  EXPECT_GT(a_both, 0.5) << "A's clusters vote for A";
  EXPECT_GT(a_both, a_alone + 0.5);
  const auto top2_of = [](const RetrievalResult& r) {
    return std::set<std::string>{r.ranking.at(0).label, r.ranking.at(1).label};
  };
  ASSERT_GE(both.result.with_evidence, 2u);
  EXPECT_EQ(top2_of(both.result), (std::set<std::string>{db[0].label, db[1].label}));
  auto ten_votes = MakeOdu();
  ASSERT_TRUE(ten_votes->Train(db).ok());
  const OduQueryDetail ten = ten_votes->QueryDetailed(b_and_a);
  EXPECT_EQ(top2_of(ten.result), (std::set<std::string>{db[0].label, db[1].label}));
  EXPECT_GT(ten.radius_px, 14.0);
  EXPECT_LT(ten.radius_px, 24.6);
  for (const char* stage : {"clustering", "quantise", "find"}) {
    EXPECT_TRUE(std::any_of(ten.result.times.stages.begin(), ten.result.times.stages.end(),
                            [&](const StageTime& t) { return t.stage == stage; }))
        << "stage " << stage << " (Table I's split of a query)";
  }
  // The plain tree (one document of the whole image) scores 2 - s of one image, at most 2.
  auto single = MakeOdu({{"scoring", "single_document"}});
  ASSERT_TRUE(single->Train(db).ok());
  const OduQueryDetail one = single->QueryDetailed(b_and_a);
  EXPECT_EQ(one.clusters_queried, 0);
  EXPECT_LE(one.best_total, 2.0);
  EXPECT_GT(one.best_total, 0.0);
}

TEST(OduFinderTest, UnknownFlagBelowThreshold) {
  const std::vector<LabeledSample> db = testing::ArtworkDatabase(6, 401, 320, 240);
  auto probe = MakeOdu();
  ASSERT_TRUE(probe->Train(db).ok());
  Sample known = db[2].sample;
  known.id = "known/query";
  known.rgb = testing::WarpedImage(known.rgb, {10.0, 0.9, 1.0});
  const OduQueryDetail k = probe->QueryDetailed(known);
  ASSERT_TRUE(k.result.status.ok());
  EXPECT_EQ(k.result.TopLabel(), db[2].label);
  ASSERT_GT(k.best_total, 0.0);
  EXPECT_EQ(k.best_total, k.result.ranking[0].score);
  for (double margin : {-1e-6, 1e-6}) {
    auto m = MakeOdu({{"unknown_threshold", k.best_total + margin}});
    ASSERT_TRUE(m->Train(db).ok());
    const RetrievalResult r = m->Query(known);
    EXPECT_EQ(r.unknown, margin > 0) << "threshold = best total " << margin;
    EXPECT_EQ(r.TopLabel(), db[2].label) << "the flag does not change the ranking";
  }
  // An artwork the database does not hold gets a lower best total than a known one.
  Sample stranger = testing::ArtworkImageSample("stranger/query", 999, 320, 240);
  const OduQueryDetail s = probe->QueryDetailed(stranger);
  ASSERT_TRUE(s.result.status.ok());
  EXPECT_LT(s.best_total, k.best_total);
  // No keypoint: no evidence, unknown, no label.
  Sample blank = known;
  blank.id = "blank/query";
  std::fill(blank.rgb.data.begin(), blank.rgb.data.end(), uint8_t{90});
  const OduQueryDetail b = probe->QueryDetailed(blank);
  ASSERT_TRUE(b.result.status.ok()) << b.result.status.message();
  EXPECT_EQ(b.keypoints, 0);
  EXPECT_TRUE(b.result.unknown);
  EXPECT_EQ(b.result.TopLabel(), "");
}

// The leaf words of every image (features from the same SIFT the method uses).
std::vector<std::vector<int>> OduWordsOf(const VocabularyTree& tree, const std::vector<LabeledSample>& images) {
  // ODUfinder's own detector: cv::SIFT with CV_8U descriptors.
  auto sift = testing::BuiltinRegistries().local_features.Create("opencv_sift", json{{"descriptor_type", "byte"}});
  EXPECT_TRUE(sift.ok());
  std::vector<std::vector<int>> words;
  for (const LabeledSample& s : images) {
    const LocalFeatureResult f = sift.value()->Detect(s.sample);
    cv::Mat rows(static_cast<int>(f.features->size()), f.features->dims, CV_8U,
                 const_cast<uint8_t*>(f.features->binary_rows.data()));
    words.push_back(tree.QuantizeToLeaves(rows).value());
  }
  return words;
}

TEST(OduFinderTest, AddingDocumentsKeepsTreeAndUpdatesIdf) {
  const std::vector<LabeledSample> all = testing::ArtworkDatabase(6, 401, 320, 240);
  const std::vector<LabeledSample> first(all.begin(), all.begin() + 4), more(all.begin() + 4, all.end());
  auto odu = MakeOdu();
  EXPECT_FALSE(odu->AddDocuments(more).ok()) << "nothing to add to before Train";
  ASSERT_TRUE(odu->Train(first).ok());
  const VocabularyTree* tree = odu->tree();
  const int nodes = tree->num_nodes();
  const std::vector<std::vector<int>> words_before = OduWordsOf(*tree, all);
  Sample new_view = all[5].sample;
  new_view.id = "new/query";
  new_view.rgb = testing::WarpedImage(new_view.rgb, {12.0, 0.9, 1.0});
  ASSERT_TRUE(odu->AddDocuments(more).ok());
  EXPECT_EQ(odu->tree(), tree);
  EXPECT_EQ(tree->num_nodes(), nodes) << "the tree is not rebuilt";
  EXPECT_EQ(tree->num_images(), 6);
  EXPECT_EQ(OduWordsOf(*tree, all), words_before) << "every descriptor keeps its word";
  // idf = ln(N / N_w) over the six documents.
  std::vector<int> holders(static_cast<size_t>(tree->num_words()), 0);
  for (const auto& words : words_before) {
    std::vector<int> distinct = words;
    std::sort(distinct.begin(), distinct.end());
    distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
    for (int w : distinct) ++holders[w];
  }
  for (int w = 0; w < tree->num_words(); ++w) {
    const double expected = holders[w] > 0 ? std::log(6.0 / holders[w]) : 0.0;
    EXPECT_NEAR(tree->word_weight(w), expected, 1e-12) << "word " << w;
  }
  EXPECT_EQ(odu->Query(new_view).TopLabel(), all[5].label) << "the added document is found";
}

// Query variants on one tree (p07_shelf's ablations): a shared tree answers as the variant's own.
TEST(OduFinderTest, SharedTreeAnswersAsItsOwnAndRefusesAdding) {
  const std::vector<LabeledSample> db = testing::ArtworkDatabase(6, 401, 320, 240);
  auto fused = MakeOdu();
  auto single_own = MakeOdu({{"scoring", "single_document"}});
  auto single_shared = MakeOdu({{"scoring", "single_document"}});
  EXPECT_FALSE(single_shared->ShareTreeOf(*fused).ok()) << "untrained";
  ASSERT_TRUE(fused->Train(db).ok());
  ASSERT_TRUE(single_own->Train(db).ok());
  ASSERT_TRUE(single_shared->ShareTreeOf(*fused).ok());
  EXPECT_EQ(single_shared->tree(), fused->tree());
  Sample q = db[3].sample;
  q.id = "shared/query";
  q.rgb = testing::WarpedImage(q.rgb, {10.0, 0.9, 1.0});
  const RetrievalResult own = single_own->Query(q), shared = single_shared->Query(q);
  ASSERT_EQ(own.ranking.size(), shared.ranking.size());
  for (size_t k = 0; k < own.ranking.size(); ++k) {
    EXPECT_EQ(own.ranking[k].label, shared.ranking[k].label);
    EXPECT_DOUBLE_EQ(own.ranking[k].score, shared.ranking[k].score);
  }
  EXPECT_FALSE(fused->AddDocuments({db[0]}).ok()) << "the tree is shared";
  auto other_tree = MakeOdu({{"tree", {{"branching", 4}}}});
  EXPECT_FALSE(other_tree->ShareTreeOf(*fused).ok());
}

TEST(OduFinderTest, BadParamsNameTheirKey) {
  const struct {
    json params;
    const char* key;
  } cases[] = {{{{"s_cluster", 0}}, "s_cluster"},
               {{{"tree", {{"branching", 1}}}}, "branching"},
               {{{"tree", {{"depth", 0}}}}, "depth"},
               {{{"segmentation", {{"r2_min", 700}}}}, "r2_min"},
               {{{"detector", {{"features", "surf"}}}}, "features"},
               {{{"cluster_queries", false}}, "cluster_queries"}};
  for (const auto& c : cases) {
    Result<std::unique_ptr<ImageRetriever>> m = OduFinder::Create(c.params);
    ASSERT_FALSE(m.ok()) << c.params.dump();
    EXPECT_NE(m.status().message().find(c.key), std::string::npos) << m.status().message();
  }
}

}  // namespace
}  // namespace perceptbench::p07
