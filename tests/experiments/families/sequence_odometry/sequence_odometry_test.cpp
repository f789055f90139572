// The sequence_odometry family end to end on tiny rendered sequences: an oracle estimator (the true
// poses) scores ATE and RPE 0, PCL GICP on a short noise-free tour stays within a stated bound, the
// trajectories are TUM files a reader gets back and the plot is a PNG shown in report.html; bad
// building or route params fail before any work naming the key.
#include "experiments/families/sequence_odometry/sequence_odometry.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <opencv2/imgcodecs.hpp>

#include <cmath>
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


// Fig. 6's measures (p05) on hand-computed cases.
TEST(OdometryMeasuresTest, HeadingErrorsAreHandComputed) {
  auto at = [](double t, double yaw_deg) {
    // Camera looking along world (cos yaw, sin yaw, 0), y down: optical axis = camera z.
    const double a = yaw_deg * 3.14159265358979323846 / 180.0;
    Eigen::Matrix3d R;
    R.col(2) = Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
    R.col(1) = Eigen::Vector3d(0.0, 0.0, -1.0);
    R.col(0) = R.col(1).cross(R.col(2));
    Pose T = Pose::Identity();
    T.linear() = R;
    return StampedPose::FromPose(t, T);
  };
  const Trajectory truth = {at(0.0, 0.0), at(1.0, 10.0), at(2.0, 179.0)};
  const Trajectory estimate = {at(0.0, 0.0), at(1.0, 7.0), at(2.0, -178.0)};
  const auto errors = odometry::HeadingErrorsDeg(truth, estimate);
  ASSERT_EQ(errors.size(), 3u);
  EXPECT_NEAR(errors[0].second, 0.0, 1e-9);
  EXPECT_NEAR(errors[1].second, -3.0, 1e-9);
  EXPECT_NEAR(errors[2].second, 3.0, 1e-9) << "wrapped across +-180 degrees";
  EXPECT_EQ(errors[2].first, 2u);
}

// A 10 x 10 grid of 5 cm cells with the column ix = 0 occupied.
worlds::OccupancyGrid WallGrid() {
  worlds::OccupancyGrid grid;
  grid.width = grid.height = 10;
  grid.resolution_m = 0.05;
  grid.cells.assign(100, worlds::OccupancyGrid::kFree);
  for (int iy = 0; iy < 10; ++iy) grid.at(0, iy) = worlds::OccupancyGrid::kOccupied;
  return grid;
}

TEST(OdometryMeasuresTest, MapRmsToStructureIsHandComputed) {
  const worlds::OccupancyGrid grid = WallGrid();
  const std::vector<Eigen::Vector3f> points = {
      {0.02f, 0.20f, 1.0f},   // in the wall's cell: 0
      {0.17f, 0.20f, 1.0f},   // cell 3: 3 cells = 0.15 m from the wall's cell
      {0.17f, 0.20f, 0.05f},  // on the floor: left out
      {0.17f, 0.20f, 2.4f},   // the ceiling: left out
      {0.80f, 0.20f, 1.0f},   // outside the grid: left out
  };
  const std::optional<double> rms = odometry::MapRmsToStructureM(grid, 0.0, points);
  ASSERT_TRUE(rms.has_value());
  EXPECT_NEAR(*rms, std::sqrt((0.0 + 0.15 * 0.15) / 2.0), 1e-6);
  EXPECT_FALSE(odometry::MapRmsToStructureM(grid, 0.0, {{0.17f, 0.2f, 0.05f}}).has_value());
  EXPECT_NEAR(*odometry::MapRmsToStructureM(grid, 1.0, {{0.17f, 0.2f, 2.0f}}), 0.15, 1e-6) << "floor at z = 1 m";
}

TEST(OdometryMeasuresTest, MapPlotColoursEachCellByItsHighestPoint) {
  const worlds::OccupancyGrid grid = WallGrid();
  const std::vector<Eigen::Vector3f> points = {{0.17f, 0.22f, 0.0f}, {0.17f, 0.22f, 1.5f}, {0.17f, 0.22f, 2.5f}};
  const std::vector<std::array<uint8_t, 3>> colors = {{0, 0, 255}, {255, 0, 0}, {0, 255, 0}};
  Result<std::string> png = odometry::MapPlotPng(grid, 0.0, points, colors, 10);  // one pixel per cell
  ASSERT_TRUE(png.ok()) << png.status().message();
  const std::vector<uchar> bytes(png->begin(), png->end());
  const cv::Mat image = cv::imdecode(bytes, cv::IMREAD_COLOR);
  ASSERT_EQ(image.rows, 10);
  ASSERT_EQ(image.cols, 10);
  // Cell (3, 4) is image row 10 - 1 - 4 = 5: the 1.5 m point's red (the 2.5 m one is above the band).
  EXPECT_EQ(image.at<cv::Vec3b>(5, 3), cv::Vec3b(0, 0, 255)) << "BGR red";
  EXPECT_EQ(image.at<cv::Vec3b>(5, 0), cv::Vec3b(200, 200, 200)) << "an occupied cell without points";
  EXPECT_EQ(image.at<cv::Vec3b>(5, 5), cv::Vec3b(245, 245, 245)) << "a free cell without points";
}

TEST_F(SequenceOdometryTest, BadFig6KeysFailBeforeWorkAtTheirLine) {
  struct Case {
    std::string add, expect;
  };
  const std::string methods = "methods:\n  - {name: p05_pcl_icp_raw, label: a}\n  - {name: p05_constrained_icp_mapper, label: c}\n";
  const std::vector<Case> cases = {
      {"frame_step: 0\n", "spec.yaml:15:"},
      {"claims:\n  - {id: x, statement: s, better: c, than: [b]}\n", "spec.yaml:16:"},
      {"claims:\n  - {id: x, statement: s, better: z, than: [a]}\n", "'z' is not a method label"},
      {"claims:\n  - {id: x, statement: s, better: c, than: [a], tours: square}\n",
       "expected all, manhattan or quasi, got 'square'"},
  };
  for (const Case& c : cases) {
    const std::string text = std::string(kOdometrySpecHead) + methods + c.add;
    auto outcome = RunExperiment(Write(text), *families_, Options("bad"));
    ASSERT_FALSE(outcome.ok()) << c.add;
    EXPECT_EQ(outcome.status().code(), StatusCode::kInvalidInput) << c.add;
    EXPECT_NE(outcome.status().message().find(c.expect), std::string::npos) << outcome.status().message();
    EXPECT_FALSE(fs::exists(dir_ / "bad" / "tiny_odometry" / "trials")) << c.add;
  }
  const std::string range = std::string(kOdometrySpecHead).replace(std::string(kOdometrySpecHead).find("{model: none}"), 13,
                                                                   "{model: kinect, max_range_m: 0.1}");
  auto outcome = RunExperiment(Write(range + methods), *families_, Options("bad"));
  ASSERT_FALSE(outcome.ok());
  EXPECT_NE(outcome.status().message().find("spec.yaml:9:"), std::string::npos) << outcome.status().message();
  EXPECT_NE(outcome.status().message().find("max_range_m"), std::string::npos) << outcome.status().message();
}

}  // namespace
}  // namespace perceptbench::experiments
