// The sequence_odometry family end to end on tiny rendered sequences: an oracle estimator (the true
// poses) scores ATE and RPE 0, PCL GICP on a short noise-free tour stays within a stated bound, the
// trajectories are TUM files a reader gets back and the plot is a PNG shown in report.html; bad
// building or route params fail before any work naming the key.
#include "experiments/families/sequence_odometry/sequence_odometry.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "datasets/core/atomic_file.h"
#include "datasets/trajectories/tum_io.h"
#include "experiments/families/sequence_odometry/odometry_family.h"
#include "experiments/runner/runner.h"
#include "methods/register_builtin.h"
#include "reports/report_writer.h"

namespace perceptbench::experiments {
namespace {

namespace fs = std::filesystem;

constexpr const char* kOdometrySpecHead = R"(id: tiny_odometry
title: tiny
task: sequence_odometry
paper: {citation: none}
seed: 4
sequences:
  - {name: tour, building: {num_floors: 1, cells_x: 3, cells_y: 3}, building_seed: 5, frames: 30}
camera: {width: 160, height: 120}
noise: {model: none}
rpe: {delta_s: 0.5}
plots: {size_px: 160, error_samples: 5}
)";

/// Reports the true pose of every frame (looked up by the frame's index): what a perfect method does.
class OracleOdometry final : public OdometryEstimator {
 public:
  explicit OracleOdometry(Trajectory truth) : truth_(std::move(truth)) {}
  std::string Name() const override { return "oracle_odometry"; }
  nlohmann::json ParamsJson() const override { return nlohmann::json::object(); }
  Status Begin(const OdometrySetup&) override {
    result_ = {};
    return Status::Ok();
  }
  OdometryStepResult Step(const SequenceFrame& frame) override {
    OdometryStepResult r;
    r.index = frame.index;
    r.timestamp_s = frame.timestamp_s;
    r.T_world_camera = truth_.at(frame.index).pose();
    result_.trajectory.push_back(StampedPose::FromPose(frame.timestamp_s, r.T_world_camera));
    return r;
  }
  OdometryResult End() override { return result_; }

 private:
  Trajectory truth_;
  OdometryResult result_;
};

class SequenceOdometryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pb_sequence_odometry_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    auto registries = std::make_shared<Registries>();
    RegisterBuiltinMethods(*registries);
    odometry::SequenceSpec s;
    s.name = "tour";
    s.building.num_floors = 1;
    s.building.cells_x = 3;
    s.building.cells_y = 3;
    s.building_seed = 5;
    s.frames = 30;
    const Trajectory truth = odometry::PlanSequence(s, 4).value().T_world_camera;
    registries->odometry.Add("oracle_odometry", "the true poses",
                             [truth](const nlohmann::json&) -> Result<std::unique_ptr<OdometryEstimator>> {
                               return std::unique_ptr<OdometryEstimator>(new OracleOdometry(truth));
                             });
    families_ = std::make_unique<FamilyRegistry>(registries);
    RegisterBuiltinFamilies(*families_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Write(const std::string& text) {
    const std::string path = (dir_ / "spec.yaml").string();
    EXPECT_TRUE(WriteFileAtomic(path, text).ok());
    return path;
  }
  RunOptions Options(const std::string& out) {
    RunOptions o;
    o.out_root = (dir_ / out).string();
    o.threads = 1;
    o.progress = Progress::Mode::kQuiet;
    return o;
  }

  fs::path dir_;
  std::unique_ptr<FamilyRegistry> families_;
};

TEST_F(SequenceOdometryTest, OracleScoresZeroAndGicpStaysWithinItsBound) {
  const std::string spec = std::string(kOdometrySpecHead) +
                           "methods:\n  - {name: oracle_odometry}\n  - {name: pcl_gicp_odometry, label: gicp}\n";
  auto outcome = RunExperiment(Write(spec), *families_, Options("run"));
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  EXPECT_EQ(outcome->failed_rows, 0u);
  const fs::path exp = dir_ / "run" / "tiny_odometry";
  auto report = reports::ReadExperimentDir(exp.string());
  ASSERT_TRUE(report.ok()) << report.status().message();
  ASSERT_EQ(report->rows.size(), 2u);
  const std::string html = ReadFile((exp / "report.html").string()).value();
  std::map<std::string, const reports::ResultRow*> by_method;
  for (const auto& row : report->rows) by_method[row.method] = &row;
  const reports::ResultRow& oracle = *by_method.at("oracle_odometry");
  const reports::ResultRow& gicp = *by_method.at("gicp");
  EXPECT_EQ(oracle.values.at("frames"), 30.0);
  EXPECT_EQ(oracle.values.at("failed_frames"), 0.0);
  EXPECT_NEAR(oracle.values.at("ate_rmse_m"), 0.0, 1e-6);
  EXPECT_NEAR(oracle.values.at("rpe_frame_m"), 0.0, 1e-6);
  EXPECT_NEAR(oracle.values.at("rpe_second_deg"), 0.0, 1e-4);
  // 30 noise-free frames (1 s at 0.4 m/s, ~0.4 m of path): frame-to-frame GICP on 5 cm voxels drifts
  // less than 5 cm (an eighth of the path) and fails no frame.
  EXPECT_GT(gicp.values.at("path_length_m"), 0.2);
  EXPECT_LT(gicp.values.at("ate_rmse_m"), 0.05);
  EXPECT_EQ(gicp.values.at("failed_frames"), 0.0);
  EXPECT_GT(gicp.values.at("ate_rmse_m"), oracle.values.at("ate_rmse_m"));
  // The TUM files read back: the estimate has a pose per frame, the truth is the planned route.
  auto estimate = ReadTumTrajectory((exp / gicp.labels.at("estimate_tum")).string());
  ASSERT_TRUE(estimate.ok()) << estimate.status().message();
  EXPECT_EQ(estimate->size(), 30u);
  auto truth = ReadTumTrajectory((exp / gicp.labels.at("truth_tum")).string());
  ASSERT_TRUE(truth.ok()) << truth.status().message();
  ASSERT_EQ(truth->size(), 30u);
  EXPECT_NEAR(((*estimate)[0].translation - (*truth)[0].translation).norm(), 0.0, 1e-6);
  // The plot is a PNG shown in the report, with the error-over-time chart.
  const std::string plot = gicp.labels.at("plot");
  const auto png = ReadFile((exp / plot).string());
  ASSERT_TRUE(png.ok()) << plot;
  EXPECT_EQ(png->substr(0, 8), "\x89PNG\r\n\x1a\n");
  EXPECT_NE(html.find("src=\"" + plot + "\""), std::string::npos);
  EXPECT_NE(html.find("ATE error over time, tour"), std::string::npos);
  int samples = 0;
  for (const auto& [key, value] : gicp.values) samples += key.rfind("ate_m@f", 0) == 0 ? 1 : 0;
  EXPECT_EQ(samples, 5);
}

TEST_F(SequenceOdometryTest, BadBuildingOrRouteFailsBeforeWorkNamingTheKey) {
  const std::string methods = "methods:\n  - {name: pcl_gicp_odometry}\n";
  struct Case {
    std::string from, to, expect;
  };
  const std::vector<Case> cases = {
      {"cells_y: 3}", "cells_y: 1}", "building"},
      {"cells_x: 3,", "cells_x: 3, no_such_field: 1,", "no_such_field"},
      {"frames: 30}", "frames: 30, route: {speed_mps: -1}}", "speed_mps"},
      {"frames: 30}", "frames: 30, floor: 3}", "floor"},
      // The corridor keeps 1 m of clearance but no door does: the key, then MakeRoute's own message (one
      // "route: " of its own, not two).
      {"frames: 30}", "frames: 30, route: {clearance_m: 1.0}}",
       "sequences[0].route: route: f0_corridor_0 to the next room: no path keeps the clearance"},
  };
  for (const Case& c : cases) {
    std::string text = std::string(kOdometrySpecHead) + methods;
    text.replace(text.find(c.from), c.from.size(), c.to);
    auto outcome = RunExperiment(Write(text), *families_, Options("bad"));
    ASSERT_FALSE(outcome.ok()) << c.to;
    EXPECT_EQ(outcome.status().code(), StatusCode::kInvalidInput) << c.to;
    EXPECT_NE(outcome.status().message().find("spec.yaml:7:"), std::string::npos) << outcome.status().message();
    EXPECT_NE(outcome.status().message().find(c.expect), std::string::npos) << outcome.status().message();
    EXPECT_FALSE(fs::exists(dir_ / "bad" / "tiny_odometry" / "trials")) << c.to;
  }
}

}  // namespace
}  // namespace perceptbench::experiments
