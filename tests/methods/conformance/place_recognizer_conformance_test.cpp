// Conformance suite of the place-recognition family: the same checks over every registered
// PlaceRecognizer, on frames of the analytic box room (sequence_conformance_data.h).
#include <gtest/gtest.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "methods/register_builtin.h"
#include "tests/methods/conformance/conformance_data.h"
#include "tests/methods/conformance/image_conformance_data.h"
#include "tests/methods/conformance/sequence_conformance_data.h"

namespace perceptbench {
namespace {

std::vector<std::string> PlaceRecognizerNames() { return testing::BuiltinRegistries().place_recognizers.Names(); }

void ExpectSamePlaceQuery(const PlaceQueryResult& a, const PlaceQueryResult& b, const std::string& what) {
  EXPECT_EQ(a.status.code(), b.status.code()) << what;
  ASSERT_EQ(a.ranking.size(), b.ranking.size()) << what;
  for (size_t i = 0; i < a.ranking.size(); ++i) {
    EXPECT_EQ(a.ranking[i].id, b.ranking[i].id) << what << " rank " << i;
    EXPECT_EQ(a.ranking[i].score, b.ranking[i].score) << what << " rank " << i;
  }
}

// Views from eight poses spread over the room, ids "place_<i>".
std::vector<SequenceFrame> PlaceFrames() {
  std::vector<SequenceFrame> frames;
  const std::vector<Eigen::Vector3d> poses = {{1.0, 1.0, 0.3}, {2.5, 1.0, 1.2},  {5.0, 1.0, 2.6},  {5.2, 3.5, -2.5},
                                              {2.0, 2.0, -0.8}, {3.0, 1.5, 3.0}, {0.8, 2.5, -1.2}, {4.0, 1.8, 0.0}};
  for (size_t i = 0; i < poses.size(); ++i) {
    frames.push_back(testing::RoomFrame(testing::ConformanceRoom(), i, poses[i], testing::SmallCamera()));
  }
  return frames;
}

std::string PlaceId(size_t i) { return "place_" + std::to_string(i); }

class PlaceRecognizerConformanceTest : public ::testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<PlaceRecognizer> Make() const {
    auto m = testing::BuiltinRegistries().place_recognizers.Create(GetParam(), nlohmann::json::object());
    EXPECT_TRUE(m.ok()) << m.status().message();
    return m.ok() ? std::move(m).value() : nullptr;
  }
  // Begin + the whole database (first `n` frames).
  void Fill(PlaceRecognizer& m, size_t n) const {
    ASSERT_TRUE(m.Begin({}).ok());
    for (size_t i = 0; i < n; ++i) ASSERT_TRUE(m.AddDatabase(frames_[i], PlaceId(i)).ok()) << PlaceId(i);
  }
  std::vector<SequenceFrame> frames_ = PlaceFrames();
};

TEST_P(PlaceRecognizerConformanceTest, ReportsItsNameParamsRoundTripAndUnknownKeys) {
  testing::ExpectNameParamsRoundTripAndUnknownKeyError(testing::BuiltinRegistries().place_recognizers, GetParam());
}

TEST_P(PlaceRecognizerConformanceTest, ADatabaseFrameRanksItselfFirst) {
  auto m = Make();
  ASSERT_NE(m, nullptr);
  Fill(*m, frames_.size());
  for (size_t i = 0; i < frames_.size(); ++i) {
    const PlaceQueryResult r = m->Query(frames_[i]);
    ASSERT_TRUE(r.status.ok()) << r.status.message();
    EXPECT_EQ(r.TopId(), PlaceId(i));
    EXPECT_FALSE(r.times.stages.empty());
    for (size_t k = 1; k < r.ranking.size(); ++k) EXPECT_GE(r.ranking[k - 1].score, r.ranking[k].score);
  }
}

TEST_P(PlaceRecognizerConformanceTest, BadInputGivesAnErrorStatusNotACrash) {
  auto m = Make();
  ASSERT_NE(m, nullptr);
  EXPECT_FALSE(m->AddDatabase(frames_[0], "a").ok()) << "AddDatabase before Begin";
  EXPECT_FALSE(m->Query(frames_[0]).status.ok()) << "Query before Begin";
  ASSERT_TRUE(m->Begin({}).ok());
  EXPECT_FALSE(m->Query(frames_[0]).status.ok()) << "empty database";
  SequenceFrame blank = frames_[1];
  blank.rgb = RgbImage();
  blank.depth = DepthImage();
  Status s = m->AddDatabase(blank, "blank_frame");
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("blank_frame"), std::string::npos) << s.message();
  EXPECT_FALSE(m->AddDatabase(frames_[0], "").ok()) << "empty id";
  ASSERT_TRUE(m->AddDatabase(frames_[0], "a").ok());
  s = m->AddDatabase(frames_[1], "a");
  EXPECT_FALSE(s.ok()) << "duplicate id";
  const PlaceQueryResult r = m->Query(blank);
  EXPECT_FALSE(r.status.ok());
  EXPECT_TRUE(r.ranking.empty());
  const PlaceQueryResult one = m->Query(frames_[0]);
  ASSERT_TRUE(one.status.ok()) << one.status.message();
  ASSERT_EQ(one.ranking.size(), 1u) << "failed adds left the database unchanged";
  ASSERT_TRUE(m->Begin({}).ok());
  EXPECT_FALSE(m->Query(frames_[0]).status.ok()) << "Begin empties the database";
}

TEST_P(PlaceRecognizerConformanceTest, IsDeterministicAcrossInstances) {
  auto a = Make();
  auto b = Make();
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  Fill(*a, 6);
  Fill(*b, 6);
  for (size_t i = 0; i < frames_.size(); ++i) ExpectSamePlaceQuery(a->Query(frames_[i]), b->Query(frames_[i]), PlaceId(i));
}

// Online use: query each frame against the ones before it, then add it; two instances interleaved
// on different orders give what each gives alone.
TEST_P(PlaceRecognizerConformanceTest, InterleavedInstancesMatchSeparateRuns) {
  const size_t n = frames_.size();
  auto online = [&](PlaceRecognizer& m, size_t i, bool reversed) {
    const size_t f = reversed ? n - 1 - i : i;
    PlaceQueryResult r = m.Query(frames_[f]);
    EXPECT_TRUE(m.AddDatabase(frames_[f], PlaceId(f)).ok());
    return r;
  };
  auto alone = Make();
  ASSERT_NE(alone, nullptr);
  std::vector<PlaceQueryResult> forward_alone, reversed_alone;
  ASSERT_TRUE(alone->Begin({}).ok());
  for (size_t i = 0; i < n; ++i) forward_alone.push_back(online(*alone, i, false));
  ASSERT_TRUE(alone->Begin({}).ok());
  for (size_t i = 0; i < n; ++i) reversed_alone.push_back(online(*alone, i, true));
  auto a = Make();
  auto b = Make();
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  ASSERT_TRUE(a->Begin({}).ok());
  ASSERT_TRUE(b->Begin({}).ok());
  for (size_t i = 0; i < n; ++i) {
    ExpectSamePlaceQuery(forward_alone[i], online(*a, i, false), "forward " + std::to_string(i));
    ExpectSamePlaceQuery(reversed_alone[i], online(*b, i, true), "reversed " + std::to_string(i));
  }
}

INSTANTIATE_TEST_SUITE_P(AllPlaceRecognizers, PlaceRecognizerConformanceTest,
                         ::testing::ValuesIn(PlaceRecognizerNames()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

}  // namespace
}  // namespace perceptbench
