// RenderedSequence (renderers/sequences/rendered_sequence.h) with the real OSMesa renderer: small
// images (80 x 60), a few frames of a tour through a one-floor building.
#include "renderers/sequences/rendered_sequence.h"

#include <gtest/gtest.h>

#include <cmath>

#include "datasets/cache/content_cache.h"
#include "datasets/core/rng.h"
#include "datasets/sequences/tum_folder.h"
#include "datasets/worlds/building_export.h"
#include "datasets/worlds/clutter_boxes.h"
#include "datasets/worlds/routes.h"
#include "renderers/osmesa/osmesa_renderer.h"
#include "tests/support/test_support.h"

namespace perceptbench {
namespace {

using test_support::FreshTempDir;

// One floor, two cells along the corridor, no furniture: fast to build and to render.
std::shared_ptr<const worlds::Building> SequenceTestBuilding() {
  static const std::shared_ptr<const worlds::Building> b = [] {
    worlds::BuildingParams p;
    p.num_floors = 1;
    p.cells_x = 2;
    p.furnished = false;
    return std::make_shared<const worlds::Building>(worlds::GenerateBuilding(p, 5).value());
  }();
  return b;
}

// Every 20th pose (2/3 s apart) of the floor tour, `n` of them.
RenderedSequenceInput SequenceTestInput(size_t n, uint64_t seed = 3) {
  RenderedSequenceInput in;
  in.building = SequenceTestBuilding();
  worlds::RouteParams route;
  route.sensor_pitch_deg = 10.0;
  const Trajectory tour = worlds::MakeRouteTrajectory(*in.building, 0, worlds::RoomTour(*in.building, 0), route, 1).value();
  for (size_t k = 0; k < n; ++k) in.T_world_camera.push_back(tour.at(20 * k));
  in.mount = {route.sensor_height_m, route.sensor_pitch_deg};
  in.seed = seed;
  in.trial_id = "tour/trial_0";
  in.name = "tour";
  return in;
}

RenderedSequenceParams SmallSequenceParams() {
  RenderedSequenceParams p;
  p.intrinsics = CameraIntrinsics::KinectV1(80, 60);
  return p;
}

void ExpectSameFrame(const SequenceFrame& a, const SequenceFrame& b) {
  EXPECT_EQ(a.index, b.index);
  EXPECT_EQ(a.timestamp_s, b.timestamp_s);
  EXPECT_EQ(a.depth.data, b.depth.data);
  EXPECT_EQ(a.rgb.data, b.rgb.data);
}

TEST(RenderedSequenceTest, FramesAreIdenticalFromWindowCacheAndFreshRender) {
  const std::string cache_dir = (FreshTempDir("seq_cache") / "cache").string();
  ContentCache cache(cache_dir);
  auto first = RenderedSequence::Create(SequenceTestInput(3), SmallSequenceParams(), nullptr, &cache);
  ASSERT_TRUE(first.ok()) << first.status().message();
  std::vector<SequenceFrame> frames;
  for (size_t i = 0; i < 3; ++i) frames.push_back((*first)->Frame(i).value());
  EXPECT_EQ((*first)->renders(), 3u);
  ExpectSameFrame((*first)->Frame(1).value(), frames[1]);  // from the window
  EXPECT_EQ((*first)->renders(), 3u);
  int valid = 0;
  for (float z : frames[0].depth.data) valid += z > 0.3f && z < 10.0f;
  EXPECT_GT(valid, 80 * 60 / 2) << "the camera looks at the building's walls";

  auto cached = RenderedSequence::Create(SequenceTestInput(3), SmallSequenceParams(), nullptr, &cache);
  auto fresh = RenderedSequence::Create(SequenceTestInput(3), SmallSequenceParams());
  ASSERT_TRUE(cached.ok() && fresh.ok());
  for (size_t i : {2u, 0u, 1u}) {
    ExpectSameFrame((*cached)->Frame(i).value(), frames[i]);
    ExpectSameFrame((*fresh)->Frame(i).value(), frames[i]);
  }
  EXPECT_EQ((*cached)->cache_hits(), 3u);
  EXPECT_EQ((*cached)->renders(), 0u);

  auto other_seed = RenderedSequence::Create(SequenceTestInput(3, 4), SmallSequenceParams(), nullptr, &cache);
  ASSERT_TRUE(other_seed.ok());
  const SequenceFrame reseeded = (*other_seed)->Frame(0).value();
  EXPECT_EQ((*other_seed)->cache_hits(), 1u) << "the render before the noise is shared across noise seeds";
  EXPECT_EQ((*other_seed)->renders(), 0u);
  EXPECT_NE(reseeded.depth.data, frames[0].depth.data) << "the noise is drawn after the cache";
  EXPECT_EQ(reseeded.rgb.data, frames[0].rgb.data) << "noise is on depth only";
  auto other_seed_fresh = RenderedSequence::Create(SequenceTestInput(3, 4), SmallSequenceParams());
  ASSERT_TRUE(other_seed_fresh.ok());
  ExpectSameFrame(reseeded, (*other_seed_fresh)->Frame(0).value());
}

TEST(RenderedSequenceTest, KinectNoiseIsSeededPerFrameFromTheTrialStream) {
  const RenderedSequenceInput in = SequenceTestInput(2);
  RenderedSequenceParams p = SmallSequenceParams();
  p.textured = false;  // the sequence draws the plain BuildingMesh, as the reference render below
  auto s = RenderedSequence::Create(in, p);
  ASSERT_TRUE(s.ok());
  auto renderer = CreateOsmesaRenderer().value();
  const MeshHandle mesh = renderer->Upload(worlds::BuildingMesh(*in.building)).value();
  RenderOptions options;
  options.mask = false;
  options.normals = true;
  const RenderedView clean =
      renderer->Render(p.intrinsics, in.T_world_camera[1].pose(), {RenderItem{mesh, Pose::Identity(), 1}}, options).value();
  const RenderedView noisy =
      ApplyKinectNoise(clean, p.kinect, StreamSeed(in.seed, in.trial_id, "kinect_noise/1")).value();
  const SequenceFrame f = (*s)->Frame(1).value();
  EXPECT_EQ(f.depth.data, noisy.depth.data);
  EXPECT_NE(f.depth.data, clean.depth.data);
  EXPECT_EQ(f.rgb.data, clean.rgb.data);
}

TEST(RenderedSequenceTest, LaserAndOdometryArePresentWhenEnabled) {
  RenderedSequenceParams p = SmallSequenceParams();
  auto plain = RenderedSequence::Create(SequenceTestInput(2), p);
  ASSERT_TRUE(plain.ok());
  EXPECT_FALSE((*plain)->Frame(1).value().laser.has_value());
  EXPECT_FALSE((*plain)->Frame(1).value().odometry.has_value());
  p.laser = true;
  p.odometry = true;
  auto s = RenderedSequence::Create(SequenceTestInput(4), p);
  ASSERT_TRUE(s.ok()) << s.status().message();
  const Trajectory& base = (*s)->BaseGroundTruth();
  for (size_t i = 0; i < 4; ++i) {
    const SequenceFrame f = (*s)->Frame(i).value();
    ASSERT_TRUE(f.laser.has_value());
    ASSERT_EQ(static_cast<int>(f.laser->ranges.size()), LaserNumBeams(p.laser_params));
    int returns = 0;
    for (float r : f.laser->ranges) returns += std::isfinite(r) && r < 15.0f;
    EXPECT_GT(returns, 0.99 * f.laser->ranges.size()) << "a closed building returns every beam";
    ASSERT_TRUE(f.odometry.has_value());
    const Eigen::Vector2d drift = f.odometry->translation().head<2>() - base[i].translation.head<2>();
    if (i == 0) {
      EXPECT_LT(drift.norm(), 1e-12) << "odometry starts at the true pose";
    } else {
      EXPECT_GT(drift.norm(), 1e-6) << "noisy odometry drifts";
      EXPECT_LT(drift.norm(), 1.0);
    }
    EXPECT_TRUE(f.T_base_laser.isApprox(BaseToLaser(p)));
  }
}

TEST(RenderedSequenceTest, BaseIsLevelOnTheFloorUnderTheCamera) {
  const RenderedSequenceInput in = SequenceTestInput(4);
  auto s = RenderedSequence::Create(in, SmallSequenceParams());
  ASSERT_TRUE(s.ok());
  const SequenceFrame f = (*s)->Frame(0).value();
  for (size_t i = 0; i < 4; ++i) {
    const Pose base = (*s)->BaseGroundTruth()[i].pose();
    EXPECT_NEAR(base.translation().z(), in.building->FloorZ(0), 1e-9);
    EXPECT_NEAR(base.linear().col(2).z(), 1.0, 1e-9) << "base z is world up";
    EXPECT_TRUE((base * f.T_base_camera).isApprox(in.T_world_camera[i].pose(), 1e-9));
  }
}

TEST(RenderedSequenceTest, RenderedSequenceRoundTripsThroughATumFolder) {
  const std::string dir = (FreshTempDir("seq_tum") / "tour").string();
  auto s = RenderedSequence::Create(SequenceTestInput(3), SmallSequenceParams());
  ASSERT_TRUE(s.ok());
  ASSERT_TRUE(WriteTumFolder(**s, dir).ok());
  auto back = TumFolderSource::Open(dir);
  ASSERT_TRUE(back.ok()) << back.status().message();
  ASSERT_EQ((*back)->size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    const SequenceFrame a = (*s)->Frame(i).value(), b = (*back)->Frame(i).value();
    EXPECT_EQ(b.rgb.data, a.rgb.data);
    // Half a 0.2 mm unit (a depth on a half unit rounds up), plus float rounding.
    for (size_t p = 0; p < a.depth.data.size(); ++p) ASSERT_NEAR(b.depth.data[p], a.depth.data[p], 0.5 / 5000 + 1e-6);
    EXPECT_TRUE((*back)->GroundTruthAt(i)->isApprox((*s)->GroundTruth()[i].pose(), 1e-12));
    EXPECT_EQ(b.intrinsics.fx, a.intrinsics.fx);
  }
}

// A box placed for one frame shows in that frame alone, with instance id 2 in the truth mask, over
// the share its silhouette predicts (the building is bare: nothing stands in front of the box).
TEST(RenderedSequenceTest, FrameObjectsShowInTheirFrameAloneWithTruthImages) {
  RenderedSequenceInput in = SequenceTestInput(3);
  RenderedSequenceParams p = SmallSequenceParams();
  p.intrinsics = CameraIntrinsics::KinectV1(160, 120);
  p.kinect_noise = false;
  p.truth_images = true;
  std::optional<worlds::OffAxisBox> box;
  size_t with_box = 0;
  for (; with_box < in.T_world_camera.size() && !box; ++with_box) {
    box = worlds::PlaceOffAxisBox(*in.building, 0, in.T_world_camera[with_box].pose(), p.intrinsics, 0.25, {}, 9).value();
  }
  ASSERT_TRUE(box.has_value()) << "no view of the tour has room for a box";
  --with_box;
  in.frame_objects.resize(in.T_world_camera.size());
  in.frame_objects[with_box].push_back({std::make_shared<Mesh>(worlds::OffAxisBoxMesh(*box)), box->T_world_box});
  const std::string cache_dir = (FreshTempDir("seq_objects") / "cache").string();
  ContentCache cache(cache_dir);
  auto s = RenderedSequence::Create(in, p, nullptr, &cache);
  ASSERT_TRUE(s.ok()) << s.status().message();
  for (size_t i = 0; i < in.T_world_camera.size(); ++i) {
    const SequenceFrame f = (*s)->Frame(i).value();
    const FrameTruth t = (*s)->Truth(i).value();
    EXPECT_EQ(t.index, i);
    ASSERT_EQ(t.mask.data.size(), f.depth.data.size());
    ASSERT_EQ(t.normals.channels, 3);
    int on_box = 0, unit_normals = 0, valid = 0;
    for (size_t q = 0; q < t.mask.data.size(); ++q) {
      on_box += t.mask.data[q] == 2;
      if (f.depth.data[q] <= 0) continue;
      ++valid;
      const Eigen::Vector3f n(t.normals.data[3 * q], t.normals.data[3 * q + 1], t.normals.data[3 * q + 2]);
      unit_normals += std::abs(n.norm() - 1.0f) < 1e-3f;
    }
    EXPECT_EQ(unit_normals, valid) << "frame " << i;
    if (i != with_box) {
      EXPECT_EQ(on_box, 0) << "frame " << i;
      continue;
    }
    EXPECT_NEAR(double(on_box) / double(t.mask.data.size()), box->silhouette_share, 0.02);
  }
  // The box is part of the frame's cache key: the same poses without it are rendered afresh.
  RenderedSequenceInput bare = SequenceTestInput(3);
  auto plain = RenderedSequence::Create(bare, p, nullptr, &cache);
  ASSERT_TRUE(plain.ok());
  const FrameTruth t = (*plain)->Truth(with_box).value();
  EXPECT_EQ((*plain)->cache_hits(), 0u);
  int on_box = 0;
  for (uint16_t id : t.mask.data) on_box += id == 2;
  EXPECT_EQ(on_box, 0);
  // Without truth_images there is no truth to ask for.
  p.truth_images = false;
  auto sensor_only = RenderedSequence::Create(in, p);
  ASSERT_TRUE(sensor_only.ok());
  EXPECT_FALSE((*sensor_only)->Truth(0).ok());
  // One list per pose, or none.
  in.frame_objects.pop_back();
  auto short_list = RenderedSequence::Create(in, p);
  ASSERT_FALSE(short_list.ok());
  EXPECT_EQ(short_list.status().message().rfind("frame_objects: 2 lists for 3 poses", 0), 0u) << short_list.status().message();
}

TEST(RenderedSequenceTest, BadInputIsNamed) {
  RenderedSequenceInput empty = SequenceTestInput(1);
  empty.T_world_camera.clear();
  auto no_poses = RenderedSequence::Create(empty, SmallSequenceParams());
  ASSERT_FALSE(no_poses.ok());
  EXPECT_NE(no_poses.status().message().find("trajectory: no poses"), std::string::npos);
  RenderedSequenceInput backwards = SequenceTestInput(2);
  std::swap(backwards.T_world_camera[0], backwards.T_world_camera[1]);
  auto unordered = RenderedSequence::Create(backwards, SmallSequenceParams());
  ASSERT_FALSE(unordered.ok());
  EXPECT_NE(unordered.status().message().find("pose 1: timestamp"), std::string::npos);
  RenderedSequenceParams p = SmallSequenceParams();
  p.laser_params.range_max_m = 0.0;
  auto bad = RenderedSequence::Create(SequenceTestInput(1), p);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.status().message().rfind("laser_params.range_max_m", 0), 0u) << bad.status().message();
}

}  // namespace
}  // namespace perceptbench
