// thumbnail_nn on frames of the analytic box room (sequence_conformance_data.h).
#include "methods/baselines/thumbnail_nn/thumbnail_nn.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/methods/conformance/sequence_conformance_data.h"

namespace perceptbench {
namespace {

// `rgb` with every value times `gain` plus `offset` (rounded, clamped): a global lighting change.
RgbImage Relit(const RgbImage& rgb, double gain, double offset) {
  RgbImage out = rgb;
  for (auto& v : out.data) v = uint8_t(std::clamp(std::lround(v * gain + offset), 0L, 255L));
  return out;
}

std::vector<SequenceFrame> DriveFrames() {
  std::vector<SequenceFrame> frames;
  const auto path = testing::DrivePath({1.0, 1.0, 0.4}, 10, 0.35, 0.25);
  for (size_t i = 0; i < path.size(); ++i) {
    frames.push_back(testing::RoomFrame(testing::ConformanceRoom(), i, path[i], CameraIntrinsics::KinectV1(96, 72)));
  }
  return frames;
}

TEST(ThumbnailNnTest, RanksTheIdenticalFrameFirstWithDistanceZero) {
  const std::vector<SequenceFrame> frames = DriveFrames();
  ThumbnailNn m{ThumbnailNnParams()};
  ASSERT_TRUE(m.Begin({}).ok());
  for (size_t i = 0; i < frames.size(); ++i) ASSERT_TRUE(m.AddDatabase(frames[i], "f" + std::to_string(i)).ok());
  for (size_t i = 0; i < frames.size(); ++i) {
    const PlaceQueryResult r = m.Query(frames[i]);
    ASSERT_TRUE(r.status.ok()) << r.status.message();
    ASSERT_EQ(r.ranking.size(), frames.size());
    EXPECT_EQ(r.TopId(), "f" + std::to_string(i));
    EXPECT_EQ(r.ranking.front().score, 0.0);
    EXPECT_LT(r.ranking[1].score, 0.0) << "other places are farther";
  }
}

// Zero-mean unit-norm thumbnails: darker and brighter revisits (gain 0.6 / 1.2, offset -10 / +10,
// clamped to 0..255, so not exactly affine) still find their place.
TEST(ThumbnailNnTest, RelitRevisitsStillFindTheirPlace) {
  const std::vector<SequenceFrame> frames = DriveFrames();
  ThumbnailNn m{ThumbnailNnParams()};
  ASSERT_TRUE(m.Begin({}).ok());
  for (size_t i = 0; i < frames.size(); ++i) ASSERT_TRUE(m.AddDatabase(frames[i], "f" + std::to_string(i)).ok());
  for (size_t i = 0; i < frames.size(); ++i) {
    for (const auto& [gain, offset] : std::vector<std::pair<double, double>>{{0.6, -10.0}, {1.2, 10.0}}) {
      SequenceFrame q = frames[i];
      q.rgb = Relit(q.rgb, gain, offset);
      const PlaceQueryResult r = m.Query(q);
      ASSERT_TRUE(r.status.ok());
      EXPECT_EQ(r.TopId(), "f" + std::to_string(i)) << "gain " << gain;
    }
  }
}

// Without normalisation an exact affine relighting (gain 0.5, no clamping) moves the thumbnail;
// with it the thumbnail is unchanged up to rounding.
TEST(ThumbnailNnTest, NormalisationRemovesAGlobalGain) {
  const RgbImage rgb = DriveFrames().front().rgb;
  const RgbImage darker = Relit(rgb, 0.5, 0.0);
  ThumbnailNnParams raw;
  raw.normalize = false;
  const auto distance = [](const std::vector<float>& a, const std::vector<float>& b) {
    double d2 = 0.0;
    for (size_t i = 0; i < a.size(); ++i) d2 += (a[i] - b[i]) * (a[i] - b[i]);
    return std::sqrt(d2);
  };
  EXPECT_LT(distance(GreyThumbnail(rgb, ThumbnailNnParams()).value(), GreyThumbnail(darker, ThumbnailNnParams()).value()),
            0.01);
  EXPECT_GT(distance(GreyThumbnail(rgb, raw).value(), GreyThumbnail(darker, raw).value()), 1.0);
}

TEST(ThumbnailNnTest, RejectsImagesItCannotDescribe) {
  ThumbnailNnParams p;
  EXPECT_FALSE(GreyThumbnail(RgbImage(), p).ok());
  EXPECT_FALSE(GreyThumbnail(RgbImage(16, 12, 3, 100), p).ok()) << "smaller than the thumbnail";
  EXPECT_FALSE(GreyThumbnail(RgbImage(64, 48, 1, 100), p).ok()) << "one channel";
  EXPECT_FALSE(GreyThumbnail(RgbImage(64, 48, 3, 100), p).ok()) << "uniform";
  const auto made = ThumbnailNn::Create(nlohmann::json{{"width", 0}});
  ASSERT_FALSE(made.ok());
  EXPECT_EQ(made.status().message().rfind("width", 0), 0u) << made.status().message();
}

}  // namespace
}  // namespace perceptbench
