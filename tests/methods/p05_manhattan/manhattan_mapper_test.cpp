// The p05 mappers of Fig. 6 (manhattan_mapper.h) on the analytic box room of the conformance data
// (exact ray-cast depth; tests/methods/conformance/sequence_conformance_data.h), with and without the
// Kinect noise model.
#include "methods/p05_manhattan/manhattan_mapper.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <nlohmann/json.hpp>

#include "methods/api/sequence_runs.h"
#include "renderers/sensors/kinect_model.h"
#include "tests/methods/conformance/sequence_conformance_data.h"

namespace perceptbench::p05 {
namespace {

constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;

std::unique_ptr<OdometryEstimator> MakeMapper(MapperRegistration r, const nlohmann::json& params = nlohmann::json::object()) {
  auto m = ManhattanMapper::Create(r, params);
  EXPECT_TRUE(m.ok()) << m.status().message();
  return m.ok() ? std::move(m).value() : nullptr;
}

// 24 frames of 0.08 m and 2 degrees: 0.5 m/s (the paper's 0.3-1 m/s) turning 12.5 deg/s at 6.25
// processed frames/s (the paper's every 4th of 25 fps), 1.8 m and 46 degrees in all.
std::vector<Eigen::Vector3d> TourPath() { return testing::DrivePath({1.2, 1.0, 0.3}, 24, 0.08, 2.0 / kDegPerRad); }

// The yaw of R (about world z) in degrees.
double Yaw(const Eigen::Matrix3d& R_world_camera) {
  const Eigen::Vector3d forward = R_world_camera.col(2);  // camera z
  return std::atan2(forward.y(), forward.x()) * kDegPerRad;
}

// |estimate - truth| of the heading at the last frame, degrees (world = first camera frame).
double FinalHeadingErrorDeg(const OdometryRun& run, const InMemoryFrameSource& source) {
  const Pose T_first = source.GroundTruth().front().pose();
  const Pose truth = source.GroundTruth().back().pose();
  const Pose estimate = T_first * run.steps.back().T_world_camera;
  double d = Yaw(estimate.linear()) - Yaw(truth.linear());
  while (d > 180.0) d -= 360.0;
  while (d < -180.0) d += 360.0;
  return std::abs(d);
}

InMemoryFrameSource WithKinectNoise(InMemoryFrameSource clean, uint64_t seed) {
  std::vector<SequenceFrame> frames;
  for (size_t i = 0; i < clean.size(); ++i) {
    SequenceFrame f = clean.Frame(i).value();
    RenderedView view;
    view.intrinsics = f.intrinsics;
    view.depth = f.depth;
    KinectNoiseParams k;
    k.max_range_m = 7.0;  // p05's 7 m range (issue 21)
    f.depth = ApplyKinectNoise(view, k, seed + i).value().depth;
    frames.push_back(std::move(f));
  }
  return InMemoryFrameSource("noisy", std::move(frames), clean.GroundTruth());
}

// With exact depth the paper's mapper follows the true path: every frame within two 2.5 cm map
// cells and 2 degrees (twice the paper's "usually the angular drift is within 1 degree").
TEST(ManhattanMapperTest, ConstrainedMapperRecoversTheTrueTrajectoryWithExactDepth) {
  auto m = MakeMapper(MapperRegistration::kConstrainedIcp);
  ASSERT_NE(m, nullptr);
  InMemoryFrameSource source =
      testing::RoomSequence("tour", testing::ConformanceRoom(), TourPath(), CameraIntrinsics::KinectV1(160, 120));
  const OdometryRun run = RunOdometry(*m, source, {});
  ASSERT_TRUE(run.result.status.ok()) << run.result.status.message();
  const Pose T_first = source.GroundTruth().front().pose();
  for (size_t i = 0; i < run.steps.size(); ++i) {
    ASSERT_TRUE(run.steps[i].status.ok()) << i << ": " << run.steps[i].status.message();
    const Pose truth = T_first.inverse() * source.GroundTruth()[i].pose();
    const Pose error = truth.inverse() * run.steps[i].T_world_camera;
    EXPECT_LT(error.translation().norm(), 0.05) << "frame " << i;
    EXPECT_LT(Eigen::AngleAxisd(error.linear()).angle() * kDegPerRad, 2.0) << "frame " << i;
  }
  // Every frame after the first registered within the paper's 20 iterations.
  for (size_t i = 1; i < run.steps.size(); ++i) {
    for (const auto& [key, value] : run.steps[i].diagnostics) {
      if (key == "icp_iterations") EXPECT_LE(value, 20.0) << "frame " << i;
    }
  }
  EXPECT_FALSE(run.result.map.empty());
  EXPECT_EQ(run.result.map.colors.size(), run.result.map.points.size());
}

// Fig. 6's claim on a Manhattan room with Kinect noise: the constrained mapper's heading drifts
// less than raw PCL ICP's over the same tour.
TEST(ManhattanMapperTest, ConstrainedHeadingDriftIsBelowRawIcpWithKinectNoise) {
  InMemoryFrameSource source = WithKinectNoise(
      testing::RoomSequence("tour", testing::ConformanceRoom(), TourPath(), CameraIntrinsics::KinectV1(160, 120)), 7);
  auto constrained = MakeMapper(MapperRegistration::kConstrainedIcp);
  auto raw = MakeMapper(MapperRegistration::kPclIcpRaw);
  ASSERT_NE(constrained, nullptr);
  ASSERT_NE(raw, nullptr);
  const OdometryRun c = RunOdometry(*constrained, source, {});
  const OdometryRun r = RunOdometry(*raw, source, {});
  ASSERT_TRUE(c.result.status.ok()) << c.result.status.message();
  ASSERT_TRUE(r.result.status.ok()) << r.result.status.message();
  const double c_deg = FinalHeadingErrorDeg(c, source), r_deg = FinalHeadingErrorDeg(r, source);
  EXPECT_LT(c_deg, r_deg) << "constrained " << c_deg << " deg, raw ICP " << r_deg << " deg";
}

// A frame without depth is lost: its step fails, it keeps the last pose, and the next frame
// registers against the map as before.
TEST(ManhattanMapperTest, ALostFrameKeepsTheLastPoseAndTheTourGoesOn) {
  auto m = MakeMapper(MapperRegistration::kConstrainedIcp);
  ASSERT_NE(m, nullptr);
  InMemoryFrameSource source =
      testing::RoomSequence("tour", testing::ConformanceRoom(), TourPath(), CameraIntrinsics::KinectV1(160, 120));
  ASSERT_TRUE(m->Begin({}).ok());
  const OdometryStepResult first = m->Step(source.Frame(0).value());
  ASSERT_TRUE(first.status.ok()) << first.status.message();
  SequenceFrame empty = source.Frame(1).value();
  empty.depth = DepthImage(empty.depth.width, empty.depth.height, 1, 0.0f);
  const OdometryStepResult lost = m->Step(empty);
  EXPECT_FALSE(lost.status.ok());
  EXPECT_NE(lost.status.message().find("too few valid normals"), std::string::npos) << lost.status.message();
  EXPECT_TRUE(lost.T_world_camera.isApprox(first.T_world_camera));
  const OdometryStepResult next = m->Step(source.Frame(2).value());
  ASSERT_TRUE(next.status.ok()) << next.status.message();
  const Pose truth = source.GroundTruth()[0].pose().inverse() * source.GroundTruth()[2].pose();
  EXPECT_LT((next.T_world_camera.translation() - truth.translation()).norm(), 0.05) << "two map cells, as above";
  EXPECT_EQ(m->End().trajectory.size(), 2u) << "the lost frame has no pose in the trajectory";
}

// Point to plane (d) takes no rotation from the Manhattan fit, so it runs none: no "manhattan" stage,
// and a Manhattan fit that cannot succeed (min_valid_pixels above the frame's pixels) loses every frame
// of (c), the first included, but none of (d).
TEST(ManhattanMapperTest, PointToPlaneRunsNoManhattanFit) {
  InMemoryFrameSource source =
      testing::RoomSequence("tour", testing::ConformanceRoom(), TourPath(), CameraIntrinsics::KinectV1(160, 120));
  const nlohmann::json unfittable = {{"msac", {{"min_valid_pixels", 160 * 120 + 1}}}};
  auto c = MakeMapper(MapperRegistration::kConstrainedIcp, unfittable);
  auto d = MakeMapper(MapperRegistration::kPclPointToPlane, unfittable);
  ASSERT_NE(c, nullptr);
  ASSERT_NE(d, nullptr);
  ASSERT_TRUE(c->Begin({}).ok());
  ASSERT_TRUE(d->Begin({}).ok());
  for (size_t i = 0; i < 4; ++i) {
    const SequenceFrame frame = source.Frame(i).value();
    const OdometryStepResult sc = c->Step(frame);
    EXPECT_FALSE(sc.status.ok()) << "frame " << i;
    EXPECT_TRUE(sc.times.Has("manhattan"));
    const OdometryStepResult sd = d->Step(frame);
    EXPECT_TRUE(sd.status.ok()) << "frame " << i << ": " << sd.status.message();
    EXPECT_FALSE(sd.times.Has("manhattan"));
    EXPECT_TRUE(sd.times.Has("normals"));
  }
  EXPECT_EQ(d->End().trajectory.size(), 4u);
}

TEST(ManhattanMapperTest, BadParamsNameTheirKey) {
  auto bad = ManhattanMapper::Create(MapperRegistration::kConstrainedIcp, {{"icp", {{"max_iterations", 0}}}});
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("max_iterations"), std::string::npos) << bad.status().message();
  auto unknown = ManhattanMapper::Create(MapperRegistration::kPclIcpRaw, {{"map_points", "corners"}});
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.status().message().find("map_points"), std::string::npos) << unknown.status().message();
}

}  // namespace
}  // namespace perceptbench::p05
