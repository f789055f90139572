// methods/common/vocabulary_tree.h: the scores of a hand-computed 3-word case (L1 and L2); on seeded
// label artwork (datasets/textures) seen under a similarity warp, the tree's top-1 equals brute-force
// matching's top-1 for SIFT (float) and ORB (binary) descriptors; an image scores best against itself;
// idf_on_db_vectors = false weights the query only (hand-computed) and is saved; save -> load gives
// identical scores and bytes; incremental adds equal one batch; a seed fixes the
// tree; params round-trip through JSON; bad params, descriptors and files are errors.
#include "methods/common/vocabulary_tree.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "datasets/core/atomic_file.h"
#include "datasets/core/params_codec.h"
#include "datasets/textures/label_artwork.h"
#include "tests/support/test_support.h"

namespace perceptbench {
namespace {

constexpr int kVocImages = 6;

cv::Mat VocOneColumn(std::vector<float> values) {
  return cv::Mat(static_cast<int>(values.size()), 1, CV_32F, values.data()).clone();
}

// Grey artwork of image `i` (320 x 240, rich style, seed 100 + i), optionally seen through a
// similarity warp (rotation 8 degrees, scale 0.9 about the centre) and a 3x3 Gaussian blur.
cv::Mat VocArtwork(int i, bool warped) {
  const RgbImage art = textures::MakeLabelArtwork(textures::ArtworkStyle::kRich, 320, 240, 100 + i).value();
  cv::Mat rgb(art.height, art.width, CV_8UC3, const_cast<uint8_t*>(art.data.data()));
  cv::Mat grey;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  if (!warped) return grey;
  cv::Mat out;
  cv::warpAffine(grey, out, cv::getRotationMatrix2D(cv::Point2f(160, 120), 8.0, 0.9), grey.size(),
                 cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  cv::GaussianBlur(out, out, cv::Size(3, 3), 0.0);
  return out;
}

struct VocImageSet {
  std::vector<cv::Mat> database, queries;  // descriptors per image
};

VocImageSet VocDescribe(const cv::Ptr<cv::Feature2D>& features) {
  VocImageSet set;
  for (int i = 0; i < kVocImages; ++i) {
    for (bool warped : {false, true}) {
      std::vector<cv::KeyPoint> keypoints;
      cv::Mat descriptors;
      features->detectAndCompute(VocArtwork(i, warped), cv::noArray(), keypoints, descriptors);
      (warped ? set.queries : set.database).push_back(descriptors);
    }
  }
  return set;
}

// Brute-force vote: every query descriptor's nearest database descriptor (L2 for float rows, Hamming
// for binary rows), kept when it passes Lowe's ratio test (nearest < 0.8 x second nearest, Lowe 2004
// Sec. 7.1), votes for its image; the top-1 is the image with most votes (ties: lower index).
int VocBruteForceTop1(const std::vector<cv::Mat>& database, const cv::Mat& query) {
  cv::Mat all;
  std::vector<int> owner;
  for (int i = 0; i < static_cast<int>(database.size()); ++i) {
    all.push_back(database[i]);
    owner.insert(owner.end(), static_cast<size_t>(database[i].rows), i);
  }
  cv::BFMatcher matcher(query.type() == CV_8U ? cv::NORM_HAMMING : cv::NORM_L2);
  std::vector<std::vector<cv::DMatch>> knn;
  matcher.knnMatch(query, all, knn, 2);
  std::vector<int> votes(database.size(), 0);
  for (const auto& m : knn) {
    if (m.size() == 2 && m[0].distance < 0.8f * m[1].distance) ++votes[owner[m[0].trainIdx]];
  }
  return static_cast<int>(std::max_element(votes.begin(), votes.end()) - votes.begin());
}

VocabularyTree VocTrainOn(const std::vector<cv::Mat>& database, const VocabularyTreeParams& params, uint64_t seed) {
  cv::Mat all;
  for (const cv::Mat& d : database) all.push_back(d);
  VocabularyTree tree = VocabularyTree::Train(all, params, seed).value();
  EXPECT_EQ(tree.AddImages(database).value(), 0);
  return tree;
}

void VocExpectTop1MatchesBruteForce(const VocImageSet& set, const VocabularyTreeParams& params) {
  const VocabularyTree tree = VocTrainOn(set.database, params, 7);
  for (int i = 0; i < kVocImages; ++i) {
    const int brute = VocBruteForceTop1(set.database, set.queries[i]);
    const auto ranking = tree.Query(set.queries[i]).value();
    ASSERT_EQ(ranking.size(), size_t{kVocImages});
    EXPECT_EQ(brute, i) << "brute force misses query " << i;
    EXPECT_EQ(ranking[0].image, brute) << "query " << i << ": tree score " << ranking[0].score;
  }
}

// Three 1-D words at 0, 10, 20 (k = 3, L = 1: one leaf per distinct training value). Database
// A = {0, 0, 10}, B = {10, 20}, C = {20}: N = 3, N_0 = 1, N_1 = N_2 = 2, so w_0 = ln 3 = 1.0986123,
// w_1 = w_2 = ln 1.5 = 0.4054651. Query {0, 10}: q = (w_0, w_1, 0).
TEST(VocabularyTreeTest, ScoresOfAHandComputedCase) {
  VocabularyTreeParams params;
  params.branching = 3;
  params.depth = 1;
  for (VocabularyNorm norm : {VocabularyNorm::kL1, VocabularyNorm::kL2}) {
    params.norm = norm;
    VocabularyTree tree = VocabularyTree::Train(VocOneColumn({0, 10, 20}), params, 1).value();
    ASSERT_EQ(tree.num_leaves(), 3);
    ASSERT_TRUE(tree.AddImages({VocOneColumn({0, 0, 10}), VocOneColumn({10, 20}), VocOneColumn({20})}).ok());
    const auto ranking = tree.Query(VocOneColumn({0, 10})).value();
    ASSERT_EQ(ranking.size(), 3u);
    EXPECT_EQ(ranking[0].image, 0);
    EXPECT_EQ(ranking[1].image, 1);
    EXPECT_EQ(ranking[2].image, 2);
    if (norm == VocabularyNorm::kL1) {
      // q / |q|_1 = (1.0986123, 0.4054651, 0) / 1.5040774 = (0.730423, 0.269577, 0);
      // A = (2.1972246, 0.4054651, 0) / 2.6026897 = (0.844213, 0.155787, 0): s = 2 x 0.113790 = 0.227581;
      // B = (0, 0.5, 0.5): s = 0.730423 + 0.230423 + 0.5 = 1.460845; C = (0, 0, 1): s = 2.
      EXPECT_NEAR(ranking[0].score, 0.227581, 1e-5);
      EXPECT_NEAR(ranking[1].score, 1.460845, 1e-5);
      EXPECT_NEAR(ranking[2].score, 2.0, 1e-12);
    } else {
      // |q|_2 = sqrt(1.0986123^2 + 0.4054651^2) = 1.1710469, |A|_2 = sqrt(2.1972246^2 + 0.4054651^2) =
      // 2.2343227: q.A = (1.0986123 x 2.1972246 + 0.4054651^2) / (1.1710469 x 2.2343227) = 0.985402,
      // s = sqrt(2 - 2 x 0.985402) = 0.170871; B = (0, 1, 1) / sqrt(2): q.B = 0.4054651 / (1.1710469 x
      // sqrt(2)) = 0.244830, s = sqrt(2 - 0.489660) = 1.228959; C = (0, 0, 1): q.C = 0, s = sqrt(2).
      EXPECT_NEAR(ranking[0].score, 0.170871, 1e-5);
      EXPECT_NEAR(ranking[1].score, 1.228959, 1e-5);
      EXPECT_NEAR(ranking[2].score, std::sqrt(2.0), 1e-12);
    }
  }
}

TEST(VocabularyTreeTest, SiftTop1EqualsBruteForceAndSelfIsBest) {
  const VocImageSet set = VocDescribe(cv::SIFT::create(400));
  VocabularyTreeParams params;
  params.branching = 8;
  params.depth = 3;
  VocExpectTop1MatchesBruteForce(set, params);
  for (VocabularyNorm norm : {VocabularyNorm::kL1, VocabularyNorm::kL2}) {
    params.norm = norm;
    params.scoring_levels = norm == VocabularyNorm::kL1 ? 1 : 3;
    const VocabularyTree tree = VocTrainOn(set.database, params, 11);
    for (int i = 0; i < kVocImages; ++i) {
      const auto ranking = tree.Query(set.database[i]).value();
      EXPECT_EQ(ranking[0].image, i);
      // L1: 2 + sum(-2 q_i) rounds to ~1e-16; L2: sqrt(2 - 2 q.d) turns that rounding into ~1e-8.
      EXPECT_NEAR(ranking[0].score, 0.0, norm == VocabularyNorm::kL1 ? 1e-12 : 1e-6);
      EXPECT_GT(ranking[1].score, 0.1) << "image " << i;
    }
  }
}

// Table I's split of a query (issue 22): quantisation, then the database search, give Query's ranking.
TEST(VocabularyTreeTest, QuantizeThenFindEqualsQuery) {
  const VocImageSet set = VocDescribe(cv::SIFT::create(300));
  VocabularyTreeParams params;
  params.branching = 6;
  params.depth = 3;
  const VocabularyTree tree = VocTrainOn(set.database, params, 5);
  for (int i = 0; i < kVocImages; ++i) {
    const auto words = tree.QuantizeToWords(set.queries[i]).value();
    ASSERT_FALSE(words.empty());
    double occurrences = 0;
    for (const auto& [word, count] : words) occurrences += count;
    EXPECT_EQ(occurrences, set.queries[i].rows) << "one leaf word per row";
    const auto split = tree.Find(words, 4);
    const auto whole = tree.Query(set.queries[i], 4).value();
    ASSERT_EQ(split.size(), whole.size());
    for (size_t k = 0; k < split.size(); ++k) {
      EXPECT_EQ(split[k].image, whole[k].image);
      EXPECT_EQ(split[k].score, whole[k].score);
    }
  }
  EXPECT_FALSE(tree.QuantizeToWords(cv::Mat(3, 2, CV_32F, cv::Scalar(0))).ok());
}

TEST(VocabularyTreeTest, OrbTop1EqualsBruteForce) {
  const VocImageSet set = VocDescribe(cv::ORB::create(500));
  ASSERT_EQ(set.database[0].type(), CV_8UC1);
  VocabularyTreeParams params;
  params.branching = 8;
  params.depth = 3;
  VocExpectTop1MatchesBruteForce(set, params);
  const VocabularyTree tree = VocTrainOn(set.database, params, 3);
  EXPECT_EQ(tree.kind(), VocabularyTree::DescriptorKind::kBinary);
  EXPECT_EQ(tree.Query(set.database[2]).value()[0].image, 2);
}

TEST(VocabularyTreeTest, SaveLoadGivesIdenticalScoresAndIncrementalEqualsBatch) {
  const VocImageSet set = VocDescribe(cv::SIFT::create(300));
  VocabularyTreeParams params;
  params.branching = 6;
  params.depth = 3;
  params.scoring_levels = 2;
  const VocabularyTree tree = VocTrainOn(set.database, params, 5);
  const auto dir = test_support::FreshTempDir("vocabulary_tree");
  const std::string path = (dir / "tree.pbvt").string();
  ASSERT_TRUE(tree.Save(path).ok());
  const VocabularyTree loaded = VocabularyTree::Load(path).value();
  EXPECT_EQ(loaded.num_nodes(), tree.num_nodes());
  EXPECT_EQ(loaded.num_images(), kVocImages);
  // Incremental: the same tree with the images added one at a time.
  cv::Mat all;
  for (const cv::Mat& d : set.database) all.push_back(d);
  VocabularyTree incremental = VocabularyTree::Train(all, params, 5).value();
  for (int i = 0; i < kVocImages; ++i) EXPECT_EQ(incremental.AddImages({set.database[i]}).value(), i);
  const std::vector<const VocabularyTree*> others{&loaded, &incremental};
  for (const cv::Mat& query : set.queries) {
    const auto expected = tree.Query(query).value();
    for (const VocabularyTree* other : others) {
      const auto got = other->Query(query).value();
      ASSERT_EQ(got.size(), expected.size());
      for (size_t r = 0; r < got.size(); ++r) {
        EXPECT_EQ(got[r].image, expected[r].image);
        EXPECT_EQ(got[r].score, expected[r].score);
      }
    }
  }
  const std::string again = (dir / "again.pbvt").string();
  ASSERT_TRUE(loaded.Save(again).ok());
  EXPECT_EQ(ReadFile(again).value(), ReadFile(path).value());
}

// SIFT's CV_8U descriptors under L2 (kByteL2) give the tree, words and scores of the float rows of the
// same values, and such a tree survives Save / Load.
TEST(VocabularyTreeTest, ByteL2TreeEqualsTheTreeOfTheSameFloats) {
  const VocImageSet bytes = VocDescribe(cv::SIFT::create(300, 3, 0.04, 10, 1.6, CV_8U));
  VocImageSet floats;
  for (const cv::Mat& d : bytes.database) floats.database.push_back(cv::Mat()), d.convertTo(floats.database.back(), CV_32F);
  for (const cv::Mat& d : bytes.queries) floats.queries.push_back(cv::Mat()), d.convertTo(floats.queries.back(), CV_32F);
  VocabularyTreeParams params;
  params.branching = 6;
  params.depth = 3;
  cv::Mat all_bytes, all_floats;
  for (const cv::Mat& d : bytes.database) all_bytes.push_back(d);
  for (const cv::Mat& d : floats.database) all_floats.push_back(d);
  VocabularyTree b = VocabularyTree::Train(all_bytes, params, 9, VocabularyTree::DescriptorKind::kByteL2).value();
  VocabularyTree f = VocabularyTree::Train(all_floats, params, 9).value();
  EXPECT_EQ(b.kind(), VocabularyTree::DescriptorKind::kByteL2);
  ASSERT_EQ(b.num_nodes(), f.num_nodes());
  EXPECT_EQ(b.QuantizeToLeaves(all_bytes).value(), f.QuantizeToLeaves(all_floats).value());
  ASSERT_TRUE(b.AddImages(bytes.database).ok());
  ASSERT_TRUE(f.AddImages(floats.database).ok());
  const auto dir = test_support::FreshTempDir("vocabulary_tree_bytes");
  const std::string path = (dir / "tree.pbvt").string();
  ASSERT_TRUE(b.Save(path).ok());
  const VocabularyTree loaded = VocabularyTree::Load(path).value();
  EXPECT_EQ(loaded.kind(), VocabularyTree::DescriptorKind::kByteL2);
  for (int i = 0; i < kVocImages; ++i) {
    const auto want = f.Query(floats.queries[i]).value();
    for (const VocabularyTree* t : {static_cast<const VocabularyTree*>(&b), &loaded}) {
      const auto got = t->Query(bytes.queries[i]).value();
      ASSERT_EQ(got.size(), want.size());
      for (size_t r = 0; r < got.size(); ++r) {
        EXPECT_EQ(got[r].image, want[r].image) << "query " << i;
        EXPECT_EQ(got[r].score, want[r].score) << "query " << i;
      }
    }
  }
  EXPECT_FALSE(b.Query(floats.queries[0]).ok()) << "a byte-L2 tree takes CV_8U rows";
  EXPECT_FALSE(VocabularyTree::Train(all_floats, params, 9, VocabularyTree::DescriptorKind::kByteL2).ok());
}

TEST(VocabularyTreeTest, SameSeedSameTreeOtherSeedOtherTree) {
  cv::Mat rows(500, 16, CV_32F);
  cv::RNG rng(42);
  rng.fill(rows, cv::RNG::UNIFORM, 0.0, 1.0);
  VocabularyTreeParams params;
  params.branching = 4;
  params.depth = 3;
  const auto dir = test_support::FreshTempDir("vocabulary_tree_seed");
  std::vector<std::string> bytes;
  for (uint64_t seed : {9u, 9u, 10u}) {
    const std::string path = (dir / ("t" + std::to_string(bytes.size()))).string();
    ASSERT_TRUE(VocabularyTree::Train(rows, params, seed).value().Save(path).ok());
    bytes.push_back(ReadFile(path).value());
  }
  EXPECT_EQ(bytes[0], bytes[1]);
  EXPECT_NE(bytes[0], bytes[2]);
  EXPECT_EQ(VocabularyTree::Train(rows, params, 9).value().num_leaves(), 64);
}

TEST(VocabularyTreeTest, BadParamsAndDescriptorsAreErrors) {
  const cv::Mat rows = VocOneColumn({0, 1, 2, 3});
  const auto error_of = [&](auto edit) {
    VocabularyTreeParams params;
    edit(params);
    return VocabularyTree::Train(rows, params, 1).status().message();
  };
  EXPECT_EQ(error_of([](auto& p) { p.branching = 1; }).rfind("branching:", 0), 0u);
  EXPECT_EQ(error_of([](auto& p) { p.depth = 0; }).rfind("depth:", 0), 0u);
  EXPECT_EQ(error_of([](auto& p) { p.depth = 10; }).rfind("depth: branching^depth", 0), 0u);
  EXPECT_EQ(error_of([](auto& p) { p.kmeans_iterations = 0; }).rfind("kmeans_iterations:", 0), 0u);
  EXPECT_EQ(error_of([](auto& p) { p.scoring_levels = 7; }).rfind("scoring_levels:", 0), 0u);
  VocabularyTreeParams params;
  params.branching = 2;
  params.depth = 2;
  EXPECT_FALSE(VocabularyTree::Train(cv::Mat(0, 1, CV_32F), params, 1).ok());
  EXPECT_FALSE(VocabularyTree::Train(cv::Mat(4, 1, CV_64F, cv::Scalar(1.0)), params, 1).ok());
  EXPECT_FALSE(VocabularyTree::Train(VocOneColumn({0, NAN}), params, 1).ok());
  VocabularyTree tree = VocabularyTree::Train(rows, params, 1).value();
  EXPECT_FALSE(tree.Query(cv::Mat(3, 2, CV_32F, cv::Scalar(0))).ok());
  EXPECT_FALSE(tree.Query(cv::Mat(3, 1, CV_8U, cv::Scalar(0))).ok());
  EXPECT_FALSE(tree.AddImages({rows, cv::Mat(1, 3, CV_32F, cv::Scalar(0))}).ok());
  EXPECT_EQ(tree.num_images(), 0);
}

TEST(VocabularyTreeTest, ParamsRoundTripThroughJson) {
  const auto parsed = params::FromJson<VocabularyTreeParams>(
      nlohmann::json{{"branching", 5}, {"depth", 4}, {"scoring_levels", 2}, {"norm", "l2"}, {"weighting", "tf"}});
  ASSERT_TRUE(parsed.ok()) << parsed.status().message();
  EXPECT_EQ(parsed->branching, 5);
  EXPECT_EQ(parsed->norm, VocabularyNorm::kL2);
  EXPECT_EQ(parsed->weighting, VocabularyWeighting::kTf);
  EXPECT_EQ(params::ToJson(*parsed)["norm"], "l2");
  EXPECT_EQ(params::FromJson<VocabularyTreeParams>(params::ToJson(*parsed))->scoring_levels, 2);
  EXPECT_FALSE(params::FromJson<VocabularyTreeParams>(nlohmann::json{{"idf_on_db_vectors", false}})->idf_on_db_vectors);
  EXPECT_FALSE(params::FromJson<VocabularyTreeParams>(nlohmann::json{{"norm", "l3"}}).ok());
  EXPECT_FALSE(params::FromJson<VocabularyTreeParams>(nlohmann::json{{"branchng", 5}}).ok());
  EXPECT_FALSE(params::FromJson<VocabularyTreeParams>(nlohmann::json{{"scoring_levels", 7}}).ok());
}

VocabularyTreeParams VocHandParams() {
  VocabularyTreeParams params;
  params.branching = 3;
  params.depth = 1;
  return params;
}

// The hand-computed case's tree: words at 0, 10, 20; database A = {0, 0, 10}, B = {10, 20}, C = {20}.
VocabularyTree VocHandTree(const VocabularyTreeParams& params) {
  VocabularyTree tree = VocabularyTree::Train(VocOneColumn({0, 10, 20}), params, 1).value();
  EXPECT_TRUE(tree.AddImages({VocOneColumn({0, 0, 10}), VocOneColumn({10, 20}), VocOneColumn({20})}).ok());
  return tree;
}

// The case above with idf_on_db_vectors = false (ODUfinder's reference code): the query keeps
// q = (w_0, w_1, 0) / |q|_1 = (0.730423, 0.269577, 0), the database vectors are plain counts:
// A = (2, 1, 0) / 3: s = 2 x (0.730423 - 0.666667) = 0.127513 (0.227581 with idf on A);
// B = (0, 0.5, 0.5) and C = (0, 0, 1) as before (their words have equal weights).
TEST(VocabularyTreeTest, IdfOffOnDatabaseVectorsWeightsOnlyTheQuery) {
  VocabularyTreeParams params = VocHandParams();
  params.idf_on_db_vectors = false;
  VocabularyTree tree = VocHandTree(params);
  double largest_weight = 0;  // the query side keeps the idf: ln 3 for the word of value 0
  for (int w = 0; w < tree.num_words(); ++w) largest_weight = std::max(largest_weight, tree.word_weight(w));
  EXPECT_NEAR(largest_weight, std::log(3.0), 1e-12);
  const auto ranking = tree.Query(VocOneColumn({0, 10})).value();
  ASSERT_EQ(ranking.size(), 3u);
  EXPECT_EQ(ranking[0].image, 0);
  EXPECT_NEAR(ranking[0].score, 0.127513, 1e-5);
  EXPECT_EQ(ranking[1].image, 1);
  EXPECT_NEAR(ranking[1].score, 1.460845, 1e-5);
  EXPECT_NEAR(ranking[2].score, 2.0, 1e-12);
  // With weighting tf every weight is 1 on both sides: the switch changes nothing.
  params.weighting = VocabularyWeighting::kTf;
  for (bool idf_on_db : {true, false}) {
    params.idf_on_db_vectors = idf_on_db;
    VocabularyTree tf = VocabularyTree::Train(VocOneColumn({0, 10, 20}), params, 1).value();
    ASSERT_TRUE(tf.AddImages({VocOneColumn({0, 0, 10}), VocOneColumn({10, 20})}).ok());
    // q = (0.5, 0.5, 0), A = (2/3, 1/3, 0): s = 1/3; B = (0, 0.5, 0.5): s = 0.5 + 0 + 0.5 = 1.
    const auto r = tf.Query(VocOneColumn({0, 10})).value();
    EXPECT_NEAR(r[0].score, 1.0 / 3.0, 1e-9) << idf_on_db;
    EXPECT_NEAR(r[1].score, 1.0, 1e-9) << idf_on_db;
  }
}

// The switch is saved; a version-1 file (written before the switch existed) loads with it on.
TEST(VocabularyTreeTest, IdfSwitchIsSavedAndVersionOneFilesLoadWithItOn) {
  const auto dir = test_support::FreshTempDir("vocabulary_tree_idf_switch");
  VocabularyTreeParams params = VocHandParams();
  params.idf_on_db_vectors = false;
  VocabularyTree tree = VocHandTree(params);
  const std::string path = (dir / "off.pbvt").string();
  ASSERT_TRUE(tree.Save(path).ok());
  const VocabularyTree loaded = VocabularyTree::Load(path).value();
  EXPECT_FALSE(loaded.params().idf_on_db_vectors);
  EXPECT_NEAR(loaded.Query(VocOneColumn({0, 10})).value()[0].score, 0.127513, 1e-5);
  // Version 1: magic (8), version (4), 4 int32 params (16), norm, weighting, kind (3), then columns.
  std::string v1 = ReadFile(path).value();
  v1[8] = 1;
  v1.erase(8 + 4 + 16 + 3, 1);
  const std::string v1_path = (dir / "v1.pbvt").string();
  ASSERT_TRUE(WriteFileAtomic(v1_path, v1).ok());
  const VocabularyTree old = VocabularyTree::Load(v1_path).value();
  EXPECT_TRUE(old.params().idf_on_db_vectors);
  EXPECT_NEAR(old.Query(VocOneColumn({0, 10})).value()[0].score, 0.227581, 1e-5);
}

TEST(VocabularyTreeTest, BadFilesAreClearErrors) {
  const auto dir = test_support::FreshTempDir("vocabulary_tree_files");
  VocabularyTreeParams params;
  params.branching = 2;
  params.depth = 2;
  VocabularyTree tree = VocabularyTree::Train(VocOneColumn({0, 1, 2, 3}), params, 1).value();
  ASSERT_TRUE(tree.AddImages({VocOneColumn({0, 3})}).ok());
  const std::string good = (dir / "good.pbvt").string();
  ASSERT_TRUE(tree.Save(good).ok());
  const std::string bytes = ReadFile(good).value();
  const auto load_error = [&](const std::string& name, const std::string& contents) {
    const std::string path = (dir / name).string();
    EXPECT_TRUE(WriteFileAtomic(path, contents).ok());
    const Status status = VocabularyTree::Load(path).status();
    EXPECT_EQ(status.code(), StatusCode::kInvalidInput) << name;
    EXPECT_EQ(status.message().rfind(path + ": not a valid vocabulary tree file", 0), 0u) << status.message();
    return status.message();
  };
  EXPECT_NE(load_error("text.pbvt", "hello, world").find("magic"), std::string::npos);
  std::string version = bytes;
  version[8] = 3;
  EXPECT_NE(load_error("version.pbvt", version).find("format version 3"), std::string::npos);
  std::string flag = bytes;
  flag[8 + 4 + 16 + 3] = 2;  // idf_on_db_vectors neither 0 nor 1
  EXPECT_NE(load_error("flag.pbvt", flag).find("idf_on_db_vectors"), std::string::npos);
  for (size_t cut : {size_t{20}, bytes.size() / 2, bytes.size() - 1}) {
    EXPECT_NE(load_error("cut.pbvt", bytes.substr(0, cut)).find("truncated"), std::string::npos) << cut;
  }
  EXPECT_NE(load_error("trailing.pbvt", bytes + "x").find("trailing"), std::string::npos);
  std::string branching = bytes;
  branching[12] = 1;  // params.branching = 1
  EXPECT_NE(load_error("params.pbvt", branching).find("branching"), std::string::npos);
  EXPECT_EQ(VocabularyTree::Load((dir / "absent.pbvt").string()).status().code(), StatusCode::kNotFound);
}

// Issue 22 (p07): Query's inverted-file score equals the L1 distance of the L1-normalised TF-IDF
// vectors computed by brute force from QuantizeToLeaves (idf = ln(N / N_w) by hand), with and without
// idf on the database vectors, and lies in [0, 2].
TEST(VocabularyTreeTest, InvertedFileScoreEqualsBruteForceAndIsIn0To2) {
  cv::RNG rng(2022);
  std::vector<cv::Mat> images;
  for (int i = 0; i < 7; ++i) {
    cv::Mat rows(40 + 10 * i, 8, CV_32F);
    rng.fill(rows, cv::RNG::UNIFORM, 0.0, 1.0);
    images.push_back(rows);
  }
  cv::Mat query(60, 8, CV_32F);
  rng.fill(query, cv::RNG::UNIFORM, 0.0, 1.0);
  for (bool idf_on_db : {true, false}) {
    VocabularyTreeParams params;
    params.branching = 3;
    params.depth = 3;
    params.idf_on_db_vectors = idf_on_db;
    const VocabularyTree tree = VocTrainOn(images, params, 11);
    const int words = tree.num_leaves();
    std::vector<std::vector<double>> counts(images.size(), std::vector<double>(words, 0.0));
    std::vector<double> holders(words, 0.0);
    for (size_t i = 0; i < images.size(); ++i) {
      const std::vector<int> leaves = tree.QuantizeToLeaves(images[i]).value();
      for (int w : leaves) counts[i][w] += 1;
      for (int w = 0; w < words; ++w) holders[w] += counts[i][w] > 0;
    }
    std::vector<double> idf(words, 0.0);
    for (int w = 0; w < words; ++w) idf[w] = holders[w] > 0 ? std::log(images.size() / holders[w]) : 0.0;
    const auto normalised = [&](const std::vector<double>& c, bool weighted) {
      std::vector<double> v(words);
      double sum = 0;
      for (int w = 0; w < words; ++w) sum += v[w] = c[w] * (weighted ? idf[w] : 1.0);
      for (double& x : v) x = sum > 0 ? x / sum : 0.0;
      return v;
    };
    std::vector<double> q_counts(words, 0.0);
    const std::vector<int> query_leaves = tree.QuantizeToLeaves(query).value();
    for (int w : query_leaves) q_counts[w] += 1;
    const std::vector<double> q = normalised(q_counts, true);
    const auto ranking = tree.Query(query).value();
    ASSERT_EQ(ranking.size(), images.size());
    for (const VocabularyMatch& m : ranking) {
      const std::vector<double> d = normalised(counts[m.image], idf_on_db);
      double l1 = 0;
      for (int w = 0; w < words; ++w) l1 += std::abs(q[w] - d[w]);
      EXPECT_NEAR(m.score, l1, 1e-9) << "image " << m.image << " idf_on_db " << idf_on_db;
      EXPECT_GE(m.score, 0.0);
      EXPECT_LE(m.score, 2.0);
    }
  }
}

// Issue 22 (p07): the trained tree and its database do not depend on OpenCV's thread count (the
// distance kernels may run vectorised, the clustering order is fixed).
TEST(VocabularyTreeTest, TreeSameForAnyThreadCount) {
  const VocImageSet set = VocDescribe(cv::SIFT::create(200));
  VocabularyTreeParams params;
  params.branching = 5;
  params.depth = 3;
  const auto dir = test_support::FreshTempDir("vocabulary_tree_threads");
  const int before = cv::getNumThreads();
  std::vector<std::string> bytes;
  for (int threads : {1, 2, 4}) {
    cv::setNumThreads(threads);
    const std::string path = (dir / ("threads" + std::to_string(threads))).string();
    ASSERT_TRUE(VocTrainOn(set.database, params, 3).Save(path).ok());
    bytes.push_back(ReadFile(path).value());
  }
  cv::setNumThreads(before);
  EXPECT_EQ(bytes[0], bytes[1]);
  EXPECT_EQ(bytes[0], bytes[2]);
}

}  // namespace
}  // namespace perceptbench
