// Conformance suite of the image-retrieval family: the same checks over every registered
// ImageRetriever. A method registered in RegisterBuiltinMethods is picked up without edits.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "experiments/evaluators/retrieval_metrics.h"
#include "methods/register_builtin.h"
#include "tests/methods/conformance/conformance_data.h"
#include "tests/methods/conformance/image_conformance_data.h"

namespace perceptbench {
namespace {

using nlohmann::json;

std::vector<std::string> RetrieverNames() { return testing::BuiltinRegistries().image_retrievers.Names(); }

void ExpectSameRetrieval(const RetrievalResult& a, const RetrievalResult& b, const std::string& what) {
  EXPECT_EQ(a.status.code(), b.status.code()) << what;
  ASSERT_EQ(a.ranking.size(), b.ranking.size()) << what;
  for (size_t i = 0; i < a.ranking.size(); ++i) {
    EXPECT_EQ(a.ranking[i].label, b.ranking[i].label) << what << " rank " << i;
    EXPECT_EQ(a.ranking[i].score, b.ranking[i].score) << what << " rank " << i;
    EXPECT_EQ(a.ranking[i].nearest_id, b.ranking[i].nearest_id) << what << " rank " << i;
  }
}

class ImageRetrieverConformanceTest : public ::testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<ImageRetriever> Make(const json& params = json::object()) const {
    Result<std::unique_ptr<ImageRetriever>> m = testing::BuiltinRegistries().image_retrievers.Create(GetParam(), params);
    EXPECT_TRUE(m.ok()) << m.status().message();
    return m.ok() ? std::move(m).value() : nullptr;
  }
  // Six artworks; each query is one of them rotated by 15-40 degrees, zoomed out and darkened.
  void SetUp() override {
    database_ = testing::ArtworkDatabase(6, 101, 320, 240);
    for (size_t i = 0; i < database_.size(); ++i) {
      const testing::ImageWarp warp{15.0 + 5.0 * i, 0.8, 0.85};
      Sample q = database_[i].sample;
      q.id = database_[i].label + "/query";
      q.rgb = testing::WarpedImage(q.rgb, warp);
      queries_.push_back({q, database_[i].label});
    }
  }
  std::vector<LabeledSample> database_, queries_;
};

TEST_P(ImageRetrieverConformanceTest, ReportsItsNameParamsRoundTripAndUnknownKeys) {
  testing::ExpectNameParamsRoundTripAndUnknownKeyError(testing::BuiltinRegistries().image_retrievers, GetParam());
}

TEST_P(ImageRetrieverConformanceTest, FindsTheRightArtworkUnderAWarp) {
  auto m = Make();
  ASSERT_NE(m, nullptr);
  ASSERT_TRUE(m->Train(database_).ok());
  std::vector<evaluators::RankedQuery> ranked;
  for (const LabeledSample& q : queries_) {
    const RetrievalResult r = m->Query(q.sample);
    ASSERT_TRUE(r.status.ok()) << q.sample.id << ": " << r.status.message();
    EXPECT_EQ(r.TopLabel(), q.label) << q.sample.id;
    EXPECT_EQ(r.ranking.size(), database_.size()) << "one entry per trained label";
    EXPECT_GE(r.with_evidence, 1u) << q.sample.id;
    EXPECT_LE(r.with_evidence, r.ranking.size()) << q.sample.id;
    EXPECT_GE(r.tied_at_top, 1u) << q.sample.id;
    EXPECT_LE(r.tied_at_top, r.with_evidence) << q.sample.id;
    for (size_t i = 1; i < r.ranking.size(); ++i) EXPECT_GE(r.ranking[i - 1].score, r.ranking[i].score);
    EXPECT_FALSE(r.times.stages.empty());
    evaluators::RankedQuery rq;
    for (const LabelScore& s : r.ranking) rq.ranking.push_back(s.label);
    rq.relevant = {q.label};
    ranked.push_back(rq);
  }
  EXPECT_DOUBLE_EQ(evaluators::RetrievalTopK(ranked, 1).value(), 1.0);
  EXPECT_DOUBLE_EQ(evaluators::MeanAveragePrecision(ranked).value(), 1.0);
}

TEST_P(ImageRetrieverConformanceTest, ADatabaseImageRanksItselfFirst) {
  auto m = Make();
  ASSERT_NE(m, nullptr);
  ASSERT_TRUE(m->Train(database_).ok());
  for (const LabeledSample& d : database_) {
    const RetrievalResult r = m->Query(d.sample);
    ASSERT_TRUE(r.status.ok()) << r.status.message();
    EXPECT_EQ(r.TopLabel(), d.label);
    EXPECT_EQ(r.ranking.front().nearest_id, d.sample.id);
  }
}

TEST_P(ImageRetrieverConformanceTest, BadTrainingIsAnErrorNamingTheSampleAndKeepsTheOldState) {
  auto m = Make();
  ASSERT_NE(m, nullptr);
  EXPECT_FALSE(m->Query(queries_[0].sample).status.ok()) << "query before Train";
  EXPECT_FALSE(m->Train({}).ok());
  ASSERT_TRUE(m->Train(database_).ok());
  std::vector<LabeledSample> unlabelled = database_;
  unlabelled[2].label = "";
  Status s = m->Train(unlabelled);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find(unlabelled[2].sample.id), std::string::npos) << s.message();
  std::vector<LabeledSample> no_image = database_;
  no_image[1].sample.rgb = RgbImage();
  s = m->Train(no_image);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find(no_image[1].sample.id), std::string::npos) << s.message();
  EXPECT_EQ(m->Query(queries_[0].sample).TopLabel(), queries_[0].label) << "the old training is kept";
}

TEST_P(ImageRetrieverConformanceTest, UnusableQueriesGiveAnErrorStatusNotACrash) {
  auto m = Make();
  ASSERT_NE(m, nullptr);
  ASSERT_TRUE(m->Train(database_).ok());
  Sample empty;
  empty.id = "no_image";
  Sample tiny;
  tiny.id = "tiny";
  tiny.rgb = RgbImage(3, 3, 3, 0);
  for (const Sample& s : {empty, tiny}) {
    const RetrievalResult r = m->Query(s);
    EXPECT_FALSE(r.status.ok()) << s.id;
    EXPECT_TRUE(r.ranking.empty()) << s.id;
  }
}

TEST_P(ImageRetrieverConformanceTest, IsDeterministicAndSafeToQueryConcurrently) {
  auto a = Make();
  auto b = Make();
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  ASSERT_TRUE(a->Train(database_).ok());
  ASSERT_TRUE(b->Train(database_).ok());
  std::vector<RetrievalResult> sequential;
  for (const auto& q : queries_) sequential.push_back(a->Query(q.sample));
  const std::vector<RetrievalResult> parallel = testing::CallOnTwoThreads<RetrievalResult>(
      queries_.size(), [&](size_t i) { return a->Query(queries_[i].sample); });
  for (size_t i = 0; i < queries_.size(); ++i) {
    ExpectSameRetrieval(sequential[i], parallel[i], queries_[i].sample.id + " concurrent");
    ExpectSameRetrieval(sequential[i], b->Query(queries_[i].sample), queries_[i].sample.id + " other instance");
  }
}

INSTANTIATE_TEST_SUITE_P(AllImageRetrievers, ImageRetrieverConformanceTest, ::testing::ValuesIn(RetrieverNames()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

}  // namespace
}  // namespace perceptbench
