#include "renderers/views/view_sampling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <set>

#include "tests/support/test_support.h"

namespace perceptbench {
namespace {

// Every pose must be a proper rotation whose z axis points at the object origin.
void ExpectLooksAtOrigin(const std::vector<Pose>& poses) {
  for (size_t i = 0; i < poses.size(); ++i) {
    const Pose& T = poses[i];
    EXPECT_NEAR(T.linear().determinant(), 1.0, 1e-9) << i;
    EXPECT_TRUE((T.linear().transpose() * T.linear()).isIdentity(1e-9)) << i;
    const Eigen::Vector3d to_origin = -T.translation().normalized();
    EXPECT_NEAR(T.linear().col(2).dot(to_origin), 1.0, 1e-9) << i;
    // The origin projects onto the optical axis.
    const Eigen::Vector3d origin_cam = T.inverse() * Eigen::Vector3d::Zero();
    EXPECT_NEAR(origin_cam.x(), 0.0, 1e-9);
    EXPECT_NEAR(origin_cam.y(), 0.0, 1e-9);
    EXPECT_GT(origin_cam.z(), 0.0);
  }
}

int DistinctDirections(const std::vector<Pose>& poses) {
  std::set<std::tuple<long, long, long>> keys;
  for (const Pose& T : poses) {
    const Eigen::Vector3d d = T.translation().normalized() * 1e4;
    keys.emplace(std::lround(d.x()), std::lround(d.y()), std::lround(d.z()));
  }
  return static_cast<int>(keys.size());
}

TEST(ViewSamplingTest, IcosahedronVerticesLevel1Gives42ViewsAtRadius) {
  ViewSamplingParams p;
  p.kind = ViewKind::kIcosahedronVertices;
  p.subdivision_level = 1;
  p.radius_m = 0.75;
  const auto poses = SampleViews(p);
  ASSERT_TRUE(poses.ok()) << poses.status().message();
  ASSERT_EQ(poses->size(), 42u);
  EXPECT_EQ(ViewCount(p), 42);
  for (const Pose& T : *poses) EXPECT_NEAR(T.translation().norm(), 0.75, 1e-9);
  ExpectLooksAtOrigin(*poses);
  EXPECT_EQ(DistinctDirections(*poses), 42);
  // Views are spread over the whole sphere: the mean direction is ~0.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Pose& T : *poses) mean += T.translation();
  EXPECT_LT(mean.norm() / 42, 1e-6);
  p.subdivision_level = 0;
  EXPECT_EQ(SampleViews(p)->size(), 12u);
  p.subdivision_level = 2;
  EXPECT_EQ(SampleViews(p)->size(), 162u);
}

TEST(ViewSamplingTest, IcosahedronFacesLikePclTesselatedSphere) {
  ViewSamplingParams p;
  p.kind = ViewKind::kIcosahedronFaces;
  for (int level : {0, 1, 2}) {
    p.subdivision_level = level;
    const auto poses = SampleViews(p);
    ASSERT_TRUE(poses.ok());
    EXPECT_EQ(poses->size(), size_t(20 * (1 << (2 * level))));
    EXPECT_EQ(int(poses->size()), ViewCount(p));
    EXPECT_EQ(DistinctDirections(*poses), int(poses->size()));
    for (const Pose& T : *poses) EXPECT_NEAR(T.translation().norm(), 1.0, 1e-9);
    ExpectLooksAtOrigin(*poses);
  }
}

TEST(ViewSamplingTest, CamerasKeepObjectUpAsImageUp) {
  ViewSamplingParams p;  // icosahedron vertices, level 1 (includes views straight from above/below)
  const std::vector<Pose> poses = SampleViews(p).value();
  for (const Pose& T : poses) {
    const Eigen::Vector3d y = T.linear().col(1);  // image down in the object frame
    if (std::abs(T.linear().col(2).z()) < 0.99) {
      EXPECT_LT(y.z(), 0.0);  // image down = object -z side
    }
  }
}

TEST(ViewSamplingTest, YawRingHasEqualYawStepsAtElevation) {
  ViewSamplingParams p;
  p.kind = ViewKind::kYawRing;
  p.count = 8;  // paper p03
  p.elevation_deg = 20;
  p.radius_m = 2.0;
  const auto poses = SampleViews(p).value();
  ASSERT_EQ(poses.size(), 8u);
  ExpectLooksAtOrigin(poses);
  for (size_t i = 0; i < poses.size(); ++i) {
    const Eigen::Vector3d e = poses[i].translation();
    EXPECT_NEAR(e.norm(), 2.0, 1e-9);
    EXPECT_NEAR(std::asin(e.z() / e.norm()) * 180 / M_PI, 20.0, 1e-9);
    const double yaw = std::atan2(e.y(), e.x()) * 180 / M_PI;
    EXPECT_NEAR(std::remainder(yaw - 45.0 * i, 360.0), 0.0, 1e-9) << i;
  }
}

TEST(ViewSamplingTest, TurntableUses15DegreeSteps) {
  ViewSamplingParams p;
  p.kind = ViewKind::kTurntable;
  p.step_deg = 15;  // paper p15
  p.elevation_deg = 35;
  const auto poses = SampleViews(p).value();
  ASSERT_EQ(poses.size(), 24u);
  EXPECT_EQ(ViewCount(p), 24);
  ExpectLooksAtOrigin(poses);
  for (size_t i = 1; i < poses.size(); ++i) {
    const Eigen::Vector3d a = poses[i - 1].translation(), b = poses[i].translation();
    const double step = std::atan2(a.x() * b.y() - a.y() * b.x(), a.x() * b.x() + a.y() * b.y()) * 180 / M_PI;
    EXPECT_NEAR(step, 15.0, 1e-9);
    EXPECT_NEAR(b.z(), a.z(), 1e-12);
  }
}

TEST(ViewSamplingTest, RobotHeadLooksDownAtTheTablePoint) {
  ViewSamplingParams p;
  p.kind = ViewKind::kRobotHead;
  p.count = 4;
  const auto poses = SampleViews(p).value();
  ASSERT_EQ(poses.size(), size_t(p.head_height_steps * p.tilt_steps * p.count));
  ExpectLooksAtOrigin(poses);
  for (const Pose& T : poses) {
    const double height = T.translation().z() + p.table_height_m;  // above the floor
    EXPECT_GE(height, 1.2 - 1e-9);
    EXPECT_LE(height, 1.6 + 1e-9);
    const double tilt = std::asin(-T.linear().col(2).z()) * 180 / M_PI;  // look-down angle
    EXPECT_GE(tilt, 30 - 1e-9);
    EXPECT_LE(tilt, 60 + 1e-9);
  }
  p.tilt_min_deg = p.tilt_max_deg = 90;  // straight down still gives valid poses
  ExpectLooksAtOrigin(SampleViews(p).value());
}

TEST(ViewSamplingTest, HemisphereGivesFig5CountsAboveTheTableAllDistinct) {
  ViewSamplingParams p;
  p.kind = ViewKind::kHemisphere;
  p.radius_m = 0.6;
  const double min_sin = std::sin(p.min_elevation_deg * test_support::kPi / 180.0);
  for (int count : {72, 111, 73, 84, 107, 79, 53, 46, 101, 60}) {  // paper p04, Fig. 5
    SCOPED_TRACE(count);
    p.count = count;
    EXPECT_EQ(ViewCount(p), count);
    const auto poses = SampleViews(p);
    ASSERT_TRUE(poses.ok()) << poses.status().message();
    ASSERT_EQ(static_cast<int>(poses->size()), count);
    ExpectLooksAtOrigin(*poses);
    EXPECT_EQ(DistinctDirections(*poses), count);
    double lowest = 1.0, highest = 0.0;
    Eigen::Vector2d mean_xy = Eigen::Vector2d::Zero();
    for (const Pose& T : *poses) {
      EXPECT_NEAR(T.translation().norm(), 0.6, 1e-9);
      const double s = T.translation().z() / 0.6;
      lowest = std::min(lowest, s);
      highest = std::max(highest, s);
      mean_xy += T.translation().head<2>() / 0.6;
    }
    EXPECT_GE(lowest, min_sin);  // every camera above the table plane, at least min_elevation_deg up
    EXPECT_GT(highest, 0.99);    // and the cap reaches up to the zenith
    EXPECT_LT(mean_xy.norm() / count, 0.05);  // spread around the object, not on one side
  }
  p.count = 0;
  EXPECT_NE(p.Validate().message().find("count"), std::string::npos);
  p.count = 10;
  p.min_elevation_deg = 90;
  EXPECT_NE(p.Validate().message().find("min_elevation_deg"), std::string::npos);
}

TEST(ViewSamplingTest, KindNamesRoundTripAndUnknownNameListsValidOnes) {
  for (ViewKind k : {ViewKind::kIcosahedronVertices, ViewKind::kIcosahedronFaces, ViewKind::kYawRing,
                     ViewKind::kTurntable, ViewKind::kRobotHead, ViewKind::kHemisphere}) {
    EXPECT_EQ(ParseViewKind(ToString(k)).value(), k);
  }
  const auto bad = ParseViewKind("icosphere");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("icosahedron_vertices"), std::string::npos);
  EXPECT_NE(bad.status().message().find("icosphere"), std::string::npos);
}

TEST(ViewSamplingTest, ValidateNamesTheBadField) {
  auto message = [](const ViewSamplingParams& p) { return p.Validate().message(); };
  ViewSamplingParams p;
  EXPECT_TRUE(p.Validate().ok());
  p.subdivision_level = 9;
  EXPECT_NE(message(p).find("subdivision_level"), std::string::npos);
  p = {};
  p.radius_m = -1;
  EXPECT_NE(message(p).find("radius_m"), std::string::npos);
  EXPECT_FALSE(SampleViews(p).ok());
  p = {};
  p.kind = ViewKind::kYawRing;
  p.count = 0;
  EXPECT_NE(message(p).find("count"), std::string::npos);
  p.count = 4;
  p.elevation_deg = 90;
  EXPECT_NE(message(p).find("elevation_deg"), std::string::npos);
  p = {};
  p.kind = ViewKind::kTurntable;
  p.step_deg = 0;
  EXPECT_NE(message(p).find("step_deg"), std::string::npos);
  p = {};
  p.kind = ViewKind::kRobotHead;
  p.head_height_min_m = 0.5;  // below the table
  EXPECT_NE(message(p).find("head_height"), std::string::npos);
  p = {};
  p.kind = ViewKind::kRobotHead;
  p.tilt_max_deg = 100;
  EXPECT_NE(message(p).find("tilt"), std::string::npos);
}

}  // namespace
}  // namespace perceptbench
