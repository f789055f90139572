// What a RenderedSequence frame looks like: the building's textured structure in the RGB, and each
// pose's lighting (worlds::Route::lighting), neither of which changes the depth. Real OSMesa renders,
// 160 x 120, Kinect noise off (exact depth), one floor without furniture.
#include <gtest/gtest.h>

#include <set>

#include "datasets/worlds/routes.h"
#include "renderers/sequences/rendered_sequence.h"

namespace perceptbench {
namespace {

RenderedSequenceInput LookInput(size_t n) {
  static const std::shared_ptr<const worlds::Building> building = [] {
    worlds::BuildingParams p;
    p.num_floors = 1;
    p.cells_x = 2;
    p.furnished = false;
    return std::make_shared<const worlds::Building>(worlds::GenerateBuilding(p, 5).value());
  }();
  RenderedSequenceInput in;
  in.building = building;
  worlds::RouteParams route;
  const Trajectory tour = worlds::MakeRouteTrajectory(*building, 0, worlds::RoomTour(*building, 0), route, 1).value();
  for (size_t k = 0; k < n; ++k) in.T_world_camera.push_back(tour.at(30 * k));
  in.mount = {route.sensor_height_m, route.sensor_pitch_deg};
  in.seed = 2;
  in.trial_id = "look";
  return in;
}

RenderedSequenceParams LookParams(bool textured) {
  RenderedSequenceParams p;
  p.intrinsics = CameraIntrinsics::KinectV1(160, 120);
  p.kinect_noise = false;
  p.textured = textured;
  return p;
}

size_t DistinctColours(const RgbImage& rgb) {
  std::set<uint32_t> colours;
  for (size_t i = 0; i + 2 < rgb.data.size(); i += 3) {
    colours.insert(uint32_t(rgb.data[i]) << 16 | uint32_t(rgb.data[i + 1]) << 8 | rgb.data[i + 2]);
  }
  return colours.size();
}

double MeanRgb(const RgbImage& rgb) {
  double s = 0;
  for (uint8_t c : rgb.data) s += c;
  return s / double(rgb.data.size());
}

// The label-coloured structure is flat-shaded planes (a handful of colours per view); the textured one
// shows brick, wood, tiles and panels (hundreds). The geometry is the same quads: depth agrees.
TEST(RenderedSequenceLookTest, TexturedStructureShowsItsArtworkInTheRgb) {
  auto plain = RenderedSequence::Create(LookInput(4), LookParams(false));
  auto textured = RenderedSequence::Create(LookInput(4), LookParams(true));
  ASSERT_TRUE(plain.ok() && textured.ok()) << plain.status().message() << textured.status().message();
  for (size_t i = 0; i < 4; ++i) {
    const SequenceFrame a = (*plain)->Frame(i).value(), b = (*textured)->Frame(i).value();
    const size_t na = DistinctColours(a.rgb), nb = DistinctColours(b.rgb);
    EXPECT_GT(nb, 200u) << "frame " << i;
    EXPECT_GT(nb, 5 * na) << "frame " << i << ": " << nb << " textured vs " << na << " plain colours";
    int agree = 0, valid = 0;
    for (size_t k = 0; k < a.depth.data.size(); ++k) {
      valid += a.depth.data[k] > 0;
      agree += a.depth.data[k] > 0 && std::abs(a.depth.data[k] - b.depth.data[k]) < 1e-3f;
    }
    EXPECT_GT(valid, int(a.depth.data.size()) / 2);
    EXPECT_GE(agree, valid * 99 / 100) << "frame " << i;
    std::printf("[ measured ] frame %zu: %zu textured vs %zu plain colours; depth within 1 mm at %d of %d\n", i, nb,
                na, agree, valid);
  }
}

// Two laps through the same pose under the lap lighting of a route (lap 1 dimmer and warmer): the RGB
// differs, the depth is identical.
TEST(RenderedSequenceLookTest, LapLightingChangesTheRgbButNotTheDepth) {
  RenderedSequenceInput in = LookInput(2);
  in.T_world_camera[1] = in.T_world_camera[0];
  in.T_world_camera[1].timestamp_s = in.T_world_camera[0].timestamp_s + 60.0;
  LightingParams dim;
  dim.intensity = 0.5;
  dim.colour = {1.0, 0.8, 0.6};
  in.lighting = {LightingParams{}, dim};
  auto sequence = RenderedSequence::Create(in, LookParams(true));
  ASSERT_TRUE(sequence.ok()) << sequence.status().message();
  const SequenceFrame lap0 = (*sequence)->Frame(0).value(), lap1 = (*sequence)->Frame(1).value();
  EXPECT_EQ(lap0.depth.data, lap1.depth.data);
  EXPECT_NE(lap0.rgb.data, lap1.rgb.data);
  EXPECT_LT(MeanRgb(lap1.rgb), 0.8 * MeanRgb(lap0.rgb));
  std::printf("[ measured ] mean RGB lap 0 %.1f, lap 1 %.1f\n", MeanRgb(lap0.rgb), MeanRgb(lap1.rgb));

  in.lighting.pop_back();
  auto short_lighting = RenderedSequence::Create(in, LookParams(true));
  ASSERT_FALSE(short_lighting.ok());
  EXPECT_EQ(short_lighting.status().message().rfind("lighting: 1 entries for 2 poses", 0), 0u)
      << short_lighting.status().message();
  in.lighting = {LightingParams{}, dim};
  in.lighting[1].intensity = -1;
  auto negative = RenderedSequence::Create(in, LookParams(true));
  ASSERT_FALSE(negative.ok());
  EXPECT_EQ(negative.status().message().rfind("lighting[1]", 0), 0u) << negative.status().message();
}

}  // namespace
}  // namespace perceptbench
