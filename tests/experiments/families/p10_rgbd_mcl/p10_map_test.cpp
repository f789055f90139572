// The p10_planar_map family end to end on a tiny rendered pass through the bare building: most
// submap planes are true planes, and those are within 2 degrees and 3 cm of them; the sizes are
// positive and per m^2 of the footprint; a bad mapping key fails before any work naming it.
#include "experiments/families/p10_rgbd_mcl/p10_map.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "datasets/core/atomic_file.h"
#include "experiments/runner/runner.h"
#include "methods/register_builtin.h"
#include "reports/report_writer.h"
#include "tests/support/test_support.h"

namespace perceptbench::experiments {
namespace {

// Line 9 is `mapping`.
constexpr const char* kPlanarMapSpec = R"(id: tiny_map
title: tiny
task: p10_planar_map
paper: {citation: none}
seed: 3
building: {num_floors: 1, cells_x: 3, cells_y: 3, furnished: FURNISHED}
building_seed: 2
waypoints: {A: 1, B: 4}
mapping: {octomap_frame_stride: 5, octomap_resolution_m: 0.1}
runs:
  - {name: pass, path: AB, frames: 20, route: {speed_mps: 0.5, sensor_height_m: 1.0}}
seeds: 1
camera: {width: 160, height: 120}
)";

class P10PlanarMapTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test_support::FreshTempDir("p10_planar_map");
    auto registries = std::make_shared<Registries>();
    RegisterBuiltinMethods(*registries);
    families_ = std::make_unique<FamilyRegistry>(registries);
    RegisterBuiltinFamilies(*families_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  // The one row of a run of the spec with `from` replaced by `to` (furnished: true unless replaced).
  Result<reports::ResultRow> RunWith(const std::string& furnished, const std::string& from = "",
                                     const std::string& to = "") {
    std::string text = kPlanarMapSpec;
    text.replace(text.find("FURNISHED"), 9, furnished);
    if (!from.empty()) text.replace(text.find(from), from.size(), to);
    const std::string path = (dir_ / "spec.yaml").string();
    PB_RETURN_IF_ERROR(WriteFileAtomic(path, text));
    RunOptions o;
    o.out_root = (dir_ / ("run_" + furnished)).string();
    o.threads = 1;
    o.progress = Progress::Mode::kQuiet;
    PB_ASSIGN_OR_RETURN(auto outcome, RunExperiment(path, *families_, o));
    EXPECT_EQ(outcome.failed_rows, 0u);
    PB_ASSIGN_OR_RETURN(auto report, reports::ReadExperimentDir((dir_ / ("run_" + furnished) / "tiny_map").string()));
    if (report.rows.size() != 1) return InternalError("expected one row");
    return report.rows.front();
  }

  std::filesystem::path dir_;
  std::unique_ptr<FamilyRegistry> families_;
};

TEST_F(P10PlanarMapTest, BareFloorPlanesAreMostlyTruePlanesAndCloseToThem) {
  const Result<reports::ResultRow> bare = RunWith("false");
  ASSERT_TRUE(bare.ok()) << bare.status().message();
  const auto& v = bare->values;
  EXPECT_EQ(v.at("frames"), 20.0);
  EXPECT_EQ(v.at("submaps"), 1.0) << "20 frames at 0.5 m/s: under 5 m of path";
  EXPECT_GE(v.at("planes_per_frame"), 1.0);
  EXPECT_GE(v.at("planes_per_submap"), 2.0);
  EXPECT_GE(v.at("matched_fraction"), 0.5) << "the bare floor holds little besides its structure";
  // Matched planes: Algorithm 1's 3 cm RANSAC band and its refit on the 1 cm-noisy frames.
  EXPECT_LT(v.at("normal_error_deg"), 2.0);
  EXPECT_LT(v.at("offset_error_m"), 0.03);
  EXPECT_GT(v.at("map_bytes"), 0.0);
  EXPECT_GT(v.at("octomap_bytes"), 0.0);
  EXPECT_NEAR(v.at("map_bytes_per_m2"), v.at("map_bytes") / v.at("footprint_m2"), 1e-6 * v.at("map_bytes_per_m2"));
  EXPECT_NEAR(v.at("clutter_per_submap"), v.at("planes_per_submap") * (1.0 - v.at("matched_fraction")), 1e-6);
}

TEST_F(P10PlanarMapTest, BadMappingKeyFailsNamingIt) {
  const Result<reports::ResultRow> bad = RunWith("false", "octomap_frame_stride: 5", "octomap_frame_stride: 0");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("spec.yaml:9:"), std::string::npos) << bad.status().message();
  EXPECT_NE(bad.status().message().find("octomap_frame_stride"), std::string::npos) << bad.status().message();
}

}  // namespace
}  // namespace perceptbench::experiments
