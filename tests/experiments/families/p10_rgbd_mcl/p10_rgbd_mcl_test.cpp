// The p10_rgbd_mcl family end to end on a tiny rendered run: with exact visual odometry and the
// initial belief at the truth both the filter and dead reckoning stay within 0.1 m; Table I and the
// claims table are in the report; an outage over frame 0 fails the rows and the run goes on; bad
// input (unknown waypoint, an outage outside the run, bad filter params) fails before any work at
// file:line:col naming the key. The planar errors on hand values.
#include "experiments/families/p10_rgbd_mcl/p10_rgbd_mcl.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>

#include "experiments/families/p10_rgbd_mcl/p10_family.h"
#include "experiments/runner/runner.h"
#include "reports/report_writer.h"
#include "tests/experiments/families/family_run_fixture.h"

namespace perceptbench::experiments {
namespace {

namespace fs = std::filesystem;

// Line 8 is `waypoints`, line 10 the run, line 16 the first method (where the bad-input cases expect
// their errors).
constexpr const char* kP10SpecHead = R"(id: tiny_p10
title: tiny
task: p10_rgbd_mcl
paper: {citation: none}
seed: 3
building: {num_floors: 1, cells_x: 3, cells_y: 3}
building_seed: 2
waypoints: {A: 1, B: 4}
runs:
  - {name: cart, path: AB, frames: 15, route: {speed_mps: 0.5, sensor_height_m: 1.0}, vo: {mean_velocity_error_mps: 0, yaw_rate_sigma_radps: 0}}
seeds: 2
camera: {width: 80, height: 60}
initial: {sigma_xy_m: 0, sigma_yaw_deg: 0}
plots: {size_px: 128}
)";

constexpr const char* kP10Methods = "methods:\n  - {name: p10_mcl_planes}\n  - {name: p10_vo_only}\n";

class P10RgbdMclTest : public FamilyRunTest {
 protected:
  P10RgbdMclTest() : FamilyRunTest("pb_p10_rgbd_mcl") {}
};

TEST_F(P10RgbdMclTest, ExactOdometryTracksWithin10cmAndTableOneIsReported) {
  auto outcome = RunExperiment(Write(std::string(kP10SpecHead) + kP10Methods), *families_, Options("run"));
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  EXPECT_EQ(outcome->failed_rows, 0u);
  const fs::path exp = dir_ / "run" / "tiny_p10";
  auto report = reports::ReadExperimentDir(exp.string());
  ASSERT_TRUE(report.ok()) << report.status().message();
  ASSERT_EQ(report->rows.size(), 4u);  // 2 seeds x 2 methods
  for (const auto& row : report->rows) {
    EXPECT_EQ(row.values.at("frames"), 15.0);
    EXPECT_GT(row.values.at("distance_m"), 0.3) << "15 frames at 0.5 m/s and 10 Hz";
    // Eq. 3's position noise (sigma 6.3 cm a step) spreads the particles; their mean stays near the
    // truth when the odometry is exact and the belief starts there.
    EXPECT_LT(row.values.at("rms_2d_m"), 0.1) << row.method << " " << row.trial_id;
    EXPECT_LE(row.values.at("max_2d_m"), 0.2) << row.method;
    EXPECT_EQ(row.values.at("diverged"), 0.0);
    EXPECT_EQ(row.values.at("failed_frames"), 0.0);
  }
  const std::string csv = ReadFile((exp / "tables" / "table1.csv").string()).value();
  EXPECT_NE(csv.find("p10_mcl_planes"), std::string::npos);
  EXPECT_NE(csv.find("n/a"), std::string::npos) << "no paper value in the file: n/a";
  const std::string claims = ReadFile((exp / "tables" / "table1_claims.csv").string()).value();
  EXPECT_NE(claims.find("confirmed"), std::string::npos) << claims;
  EXPECT_EQ(claims.find("p10_vo_only"), std::string::npos) << "dead reckoning claims nothing";
}

TEST_F(P10RgbdMclTest, OutageOverFrameZeroFailsTheRowsAndTheRunGoesOn) {
  std::string text = std::string(kP10SpecHead) + kP10Methods;
  const std::string from = "yaw_rate_sigma_radps: 0}";
  text.replace(text.find(from), from.size(), "yaw_rate_sigma_radps: 0, outages: [{start_s: 0, end_s: 0.5}]}");
  auto outcome = RunExperiment(Write(text), *families_, Options("outage"));
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  EXPECT_EQ(outcome->failed_rows, 4u);
}

// The OpenCV RGB-D odometry as the odometer: every frame gets a reading, the rows are complete.
TEST_F(P10RgbdMclTest, RgbdOdometryFeedsTheFilter) {
  std::string text = std::string(kP10SpecHead) + kP10Methods;
  const std::string from = "vo: {mean_velocity_error_mps: 0, yaw_rate_sigma_radps: 0}}";
  text.replace(text.find(from), from.size(), "vo_method: {name: opencv_rgbd_odometry}}");
  auto outcome = RunExperiment(Write(text), *families_, Options("rgbd"));
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  EXPECT_EQ(outcome->failed_rows, 0u);
  auto report = reports::ReadExperimentDir((dir_ / "rgbd" / "tiny_p10").string());
  ASSERT_TRUE(report.ok()) << report.status().message();
  ASSERT_EQ(report->rows.size(), 4u);
  for (const auto& row : report->rows) {
    EXPECT_GE(row.values.at("vo_outage_frames"), 0.0);
    EXPECT_LT(row.values.at("vo_outage_frames"), 15.0) << "the odometer tracks some of the frames";
    EXPECT_TRUE(std::isfinite(row.values.at("rms_2d_m")));
  }
}

TEST_F(P10RgbdMclTest, BadInputFailsBeforeWorkNamingTheKey) {
  struct Case {
    std::string from, to, line, expect;
  };
  const std::vector<Case> cases = {
      {"path: AB", "path: AZ", "spec.yaml:10:", "unknown waypoint 'Z'"},
      {"vo: {mean_velocity_error_mps: 0, yaw_rate_sigma_radps: 0}}", "vo_method: {name: no_such_odometry}}",
       "spec.yaml:10:", "no_such_odometry"},
      {"B: 4}", "B: 999}", "spec.yaml:8:", "not a room of floor 0"},
      {"yaw_rate_sigma_radps: 0}", "yaw_rate_sigma_radps: 0, outages: [{start_s: 1, end_s: 60}]}", "spec.yaml:10:",
       "not inside the run"},
      {"{name: p10_mcl_planes}", "{name: p10_mcl_planes, params: {particles: 0}}", "spec.yaml:16:", "particles"},
      {"{name: p10_mcl_planes}", "{name: p10_mcl_planes, params: {likelihood: {beta: 1.5}}}", "spec.yaml:16:",
       "likelihood.beta"},
      {"{name: p10_mcl_planes}", "{name: p10_mcl_planes, params: {likelihood: {sigma_r2: 0}}}", "spec.yaml:16:",
       "likelihood.sigma_r2"},
      // Room A keeps 1 m of clearance but no door does: the key, then MakeRoute's own message (one
      // "route: " of its own, not two).
      {"sensor_height_m: 1.0}", "sensor_height_m: 1.0, clearance_m: 1.0}", "spec.yaml:10:",
       "runs[0].route: route: f0_office_1 to the next room: no path keeps the clearance"},
  };
  for (const Case& c : cases) {
    std::string text = std::string(kP10SpecHead) + kP10Methods;
    text.replace(text.find(c.from), c.from.size(), c.to);
    auto outcome = RunExperiment(Write(text), *families_, Options("bad"));
    ASSERT_FALSE(outcome.ok()) << c.to;
    EXPECT_EQ(outcome.status().code(), StatusCode::kInvalidInput) << c.to;
    EXPECT_NE(outcome.status().message().find(c.line), std::string::npos) << outcome.status().message();
    EXPECT_NE(outcome.status().message().find(c.expect), std::string::npos) << outcome.status().message();
    EXPECT_FALSE(fs::exists(dir_ / "bad" / "tiny_p10" / "trials")) << c.to;
  }
}

// Hand values: errors 0, 1, 4, 4, 4, 0 m at 1 s steps; divergence over 3 m for 2 s or longer.
TEST(P10PlanarErrors, HandValues) {
  p10mcl::MclFamilyParams p;
  p.within_m = 0.5;
  p.divergence_m = 3.0;
  p.divergence_s = 2.0;
  const std::vector<double> t = {0, 1, 2, 3, 4, 5};
  const std::vector<double> dx = {0, 1, 4, 4, 4, 0};
  std::vector<Eigen::Vector3d> truth, estimate;
  for (double d : dx) {
    truth.emplace_back(0, 0, 0.1);
    estimate.emplace_back(d, 0, 0.1 + (d > 0 ? 0.2 : 0.0));
  }
  const p10mcl::PlanarErrors e = p10mcl::ComputePlanarErrors(t, truth, estimate, p);
  EXPECT_NEAR(e.rms_m, std::sqrt((1.0 + 3 * 16.0) / 6.0), 1e-12);
  EXPECT_NEAR(e.mean_m, 13.0 / 6.0, 1e-12);
  EXPECT_EQ(e.max_m, 4.0);
  EXPECT_EQ(e.final_m, 0.0);
  EXPECT_NEAR(e.within_fraction, 2.0 / 6.0, 1e-12);
  EXPECT_NEAR(e.yaw_rms_deg, std::sqrt(4 * 0.04 / 6.0) * 180.0 / M_PI, 1e-9);
  EXPECT_EQ(e.longest_over_s, 2.0);
  EXPECT_TRUE(e.diverged);
  p.divergence_s = 2.5;
  EXPECT_FALSE(p10mcl::ComputePlanarErrors(t, truth, estimate, p).diverged);
}

}  // namespace
}  // namespace perceptbench::experiments
