// The surface_reconstruction family (paper p14) end to end on a tiny configuration: real OSMesa renders,
// the Kinect model, a real registered reconstructor, ground truth against the CAD mesh, an off-screen
// picture per row written as a per-trial artifact and shown in report.html, thread independence, and spec
// errors before any work.
#include "experiments/families/p14_gng/surface_reconstruction.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <map>

#include "datasets/core/atomic_file.h"
#include "datasets/mesh_io/mesh_loader.h"
#include "datasets/procedural/primitives.h"
#include "experiments/runner/runner.h"
#include "reports/csv_writer.h"
#include "reports/report_writer.h"

namespace perceptbench::experiments {
namespace {

namespace fs = std::filesystem;

constexpr const char* kP14Spec = R"(id: tiny_surface
title: tiny
task: surface_reconstruction
paper: {citation: none}
seed: 5
dataset: {kind: procedural, categories: [box, bowl], instances_per_category: 1}
view: {kind: yaw_ring, count: 3, elevation_deg: 35, radius_m: 0.9}
camera: {width: 320, height: 240}
max_points: 600
noise: {model: kinect, added_sigma_mm: [0, 3]}
protocol: {sweep: {key: "methods[0].params.search_radius_m", values: [0.02, 0.04], label: radius, metrics: [chamfer_mm]}}
ground_truth: {coverage_tolerance_mm: 5}
pictures: {methods: [gp3], width: 160, height: 120}
methods:
  - {name: pcl_greedy_projection, label: gp3, params: {search_radius_m: 0.03}}
)";

class SurfaceReconstructionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pb_p14_surface_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    RegisterBuiltinFamilies(families_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Write(const std::string& text) {
    const std::string path = (dir_ / "spec.yaml").string();
    EXPECT_TRUE(WriteFileAtomic(path, text).ok());
    return path;
  }
  RunOptions Options(const std::string& out, int threads = 1) {
    RunOptions o;
    o.out_root = (dir_ / out).string();
    o.threads = threads;
    o.progress = Progress::Mode::kQuiet;
    return o;
  }
  std::string RowsWithoutTimings(const std::string& out) {
    auto report = reports::ReadExperimentDir((dir_ / out / "tiny_surface").string());
    EXPECT_TRUE(report.ok()) << report.status().message();
    return reports::FormatResultsCsv(report->rows, /*include_timings=*/false).value();
  }

  fs::path dir_;
  FamilyRegistry families_;
};

TEST_F(SurfaceReconstructionTest, ReconstructsScoresAndDrawsEveryTrial) {
  auto outcome = RunExperiment(Write(kP14Spec), families_, Options("one"));
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  EXPECT_EQ(outcome->planned, 8u);  // 2 sweep values (protocol.sweep) x 2 noise levels x 2 models
  EXPECT_EQ(outcome->failed_rows, 0u);
  auto report = reports::ReadExperimentDir((dir_ / "one" / "tiny_surface").string());
  ASSERT_TRUE(report.ok()) << report.status().message();
  ASSERT_EQ(report->rows.size(), 8u);
  const std::string html = ReadFile((dir_ / "one" / "tiny_surface" / "report.html").string()).value();
  for (const auto& row : report->rows) {
    EXPECT_EQ(row.method, "gp3");
    EXPECT_EQ(row.labels.at("method_name"), "pcl_greedy_projection");
    EXPECT_EQ(row.trial_id.rfind("search_radius_m=" + row.labels.at("sweep.search_radius_m") + "/added_sigma_mm=", 0), 0u);
    EXPECT_LE(row.values.at("points"), 600.0) << row.trial_id;
    EXPECT_GT(row.values.at("points"), 100.0) << row.trial_id;
    EXPECT_GT(row.values.at("triangles"), 0.0) << row.trial_id;
    // Greedy projection keeps (voxelised) input points as vertices: within a few mm of the true surface
    // without added noise; covering most of it.
    if (row.values.at("added_sigma_mm") == 0) {
      EXPECT_LT(row.values.at("accuracy_mm"), 4.0) << row.trial_id;
      EXPECT_GT(row.values.at("coverage"), 0.5) << row.trial_id;
    }
    EXPECT_GE(row.values.at("hausdorff_mm"), row.values.at("chamfer_mm")) << row.trial_id;
    // The picture is a PNG file in the trial's artifact folder, named by its path in the row.
    const std::string picture = row.labels.at("picture");
    EXPECT_EQ(picture.rfind("artifacts/", 0), 0u) << picture;
    const auto png = ReadFile((dir_ / "one" / "tiny_surface" / picture).string());
    ASSERT_TRUE(png.ok()) << picture;
    EXPECT_EQ(png->substr(0, 8), "\x89PNG\r\n\x1a\n") << picture;
    EXPECT_NE(html.find("src=\"" + picture + "\""), std::string::npos) << "picture not shown: " << picture;
  }
  std::map<std::string, double> metrics;
  for (const auto& m : report->metrics) metrics[m.name] = m.value;
  // Added noise makes every ground-truth error worse.
  EXPECT_GT(metrics.at("accuracy_mm/added_sigma_mm=3/gp3@search_radius_m=0.02"),
            metrics.at("accuracy_mm/added_sigma_mm=0/gp3@search_radius_m=0.02"));
  EXPECT_GT(metrics.at("reconstruct_ms_mean/gp3@search_radius_m=0.04"), 0.0);
  // The sweep's chart of the one metric group it names (protocol.sweep.metrics), none of the others.
  EXPECT_NE(html.find("<h3>chamfer_mm vs radius</h3>"), std::string::npos) << "no sweep chart";
  EXPECT_EQ(html.find("<h3>eps_mm vs radius</h3>"), std::string::npos) << "an unnamed group is charted";
  EXPECT_NE(html.find("chamfer_mm vs added isotropic noise"), std::string::npos) << "no noise chart";
}

TEST_F(SurfaceReconstructionTest, ResultsDoNotDependOnThreads) {
  const std::string spec = Write(kP14Spec);
  ASSERT_TRUE(RunExperiment(spec, families_, Options("one", 1)).ok());
  ASSERT_TRUE(RunExperiment(spec, families_, Options("two", 2)).ok());
  EXPECT_EQ(RowsWithoutTimings("one"), RowsWithoutTimings("two"));
}

// dataset kind mesh_folder: categories from models.yaml, one trial per model, ground truth against the
// user's mesh read in millimetres.
TEST_F(SurfaceReconstructionTest, MillimetreMeshFolderReconstructsEveryModel) {
  const fs::path folder = dir_ / "meshes";
  fs::create_directories(folder);
  Mesh box = procedural::MakeBox(0.20, 0.14, 0.10), can = procedural::MakeCylinder(0.05, 0.15);
  for (Mesh* m : {&box, &can}) {
    for (auto& v : m->vertices) v *= 1000.0f;
  }
  ASSERT_TRUE(SaveMeshPly(box, (folder / "Big Box.ply").string(), PlyEncoding::kBinaryLittleEndian, PlyUnits::kMillimetres).ok());
  ASSERT_TRUE(SaveMeshPly(can, (folder / "can.ply").string(), PlyEncoding::kBinaryLittleEndian, PlyUnits::kMillimetres).ok());
  ASSERT_TRUE(WriteFileAtomic((folder / "models.yaml").string(),
                              "units: millimetres\nmodels:\n  Big Box: {category: box}\n  can: {category: can}\n").ok());
  std::string text = kP14Spec;
  const std::string procedural = "{kind: procedural, categories: [box, bowl], instances_per_category: 1}";
  text.replace(text.find(procedural), procedural.size(), "{kind: mesh_folder, path: \"" + folder.string() + "\"}");
  text.replace(text.find("protocol:"), text.find("ground_truth:") - text.find("protocol:"), "");
  auto outcome = RunExperiment(Write(text), families_, Options("folder"));
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  EXPECT_EQ(outcome->planned, 2u * 2);  // 2 models x 2 added-noise levels
  EXPECT_EQ(outcome->failed_rows, 0u) << outcome->first_failure;
  auto report = reports::ReadExperimentDir((dir_ / "folder" / "tiny_surface").string());
  ASSERT_TRUE(report.ok()) << report.status().message();
  std::map<std::string, std::string> category_of;
  for (const auto& r : report->rows) {
    category_of[r.labels.at("model")] = r.labels.at("category");
    // A reconstruction of the 10-20 cm objects lies within centimetres of the true surface (not metres).
    if (r.method == "gp3") EXPECT_LT(r.values.at("chamfer_mm"), 30.0) << r.trial_id;
  }
  EXPECT_EQ(category_of, (std::map<std::string, std::string>{{"big_box", "box"}, {"can", "can"}}));
  EXPECT_TRUE(fs::exists(dir_ / "folder" / "tiny_surface" / "tables" / "dataset_models.csv"));
}

TEST_F(SurfaceReconstructionTest, BadSpecsAreRejectedBeforeWork) {
  auto expect_error = [&](std::string text, const std::string& from, const std::string& to, const std::string& msg) {
    text.replace(text.find(from), from.size(), to);
    auto r = RunExperiment(Write(text), families_, Options("bad"));
    ASSERT_FALSE(r.ok()) << to;
    EXPECT_NE(r.status().message().find(msg), std::string::npos) << r.status().message();
  };
  expect_error(kP14Spec, "name: pcl_greedy_projection", "name: gng_nope", "unknown surface_reconstruction method");
  expect_error(kP14Spec, "params.search_radius_m\"", "params.no_such_param\"", "no_such_param");
  expect_error(kP14Spec, "methods: [gp3]", "methods: [nobody]", "unknown label 'nobody'");
  expect_error(kP14Spec, "added_sigma_mm: [0, 3]", "added_sigma_mm: [0, 0]", "duplicate value");
  expect_error(kP14Spec, "categories: [box, bowl]", "categories: [box, spaceship]", "spaceship");
}

}  // namespace
}  // namespace perceptbench::experiments
