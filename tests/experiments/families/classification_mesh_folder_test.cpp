// The classification family on a user's mesh folder (dataset kind mesh_folder) end to end: a folder of
// boxes and cylinders written in millimetres with the project's PLY writer, a models.yaml sidecar with
// two categories, real renders, the real pcl_vfh_nn baseline, real report files.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <set>

#include "datasets/core/atomic_file.h"
#include "datasets/mesh_io/mesh_loader.h"
#include "datasets/procedural/primitives.h"
#include "experiments/runner/runner.h"
#include "reports/report_writer.h"

namespace perceptbench::experiments {
namespace {

namespace fs = std::filesystem;

// kMeshFolderSpec with <PATH> replaced by the mesh folder.
constexpr const char* kMeshFolderSpec = R"(id: own_meshes
title: own meshes
task: classification
paper: {citation: none}
seed: 5
dataset: {kind: mesh_folder, path: <PATH>, train_instances: 1}
train_views: {kind: icosahedron_vertices, level: 1, radius_m: 0.8}
test_views: {kind: yaw_ring, count: 2, elevation_deg: 20, radius_m: 0.8}
camera: {width: 320, height: 240}
methods:
  - {name: pcl_vfh_nn, params: {metric: chi_square}}
)";

// Categories for every model; units set (or not) by the caller's first line.
constexpr const char* kSidecarModels = R"(models:
  Box A: {category: box}
  box a.ply: {category: box}
  Tall Can: {category: can}
  Can-2: {category: can}
)";

Mesh Millimetres(Mesh mesh) {
  for (auto& v : mesh.vertices) v *= 1000.0f;
  return mesh;
}

class ClassificationMeshFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pb_mesh_folder_cls_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    folder_ = dir_ / "My Meshes";
    fs::create_directories(folder_ / "Tall Can");
    // Two boxes at the top level (their names collide as ids), a can in its own sub-folder, one at the top.
    ASSERT_TRUE(SaveMeshPly(Millimetres(procedural::MakeBox(0.20, 0.12, 0.10)), (folder_ / "Box A.ply").string(),
                            PlyEncoding::kBinaryLittleEndian, PlyUnits::kMillimetres).ok());
    ASSERT_TRUE(SaveMeshPly(Millimetres(procedural::MakeBox(0.16, 0.10, 0.08)), (folder_ / "box a.ply").string(),
                            PlyEncoding::kAscii, PlyUnits::kMillimetres).ok());
    ASSERT_TRUE(SaveMeshPly(Millimetres(procedural::MakeCylinder(0.04, 0.20)), (folder_ / "Tall Can" / "mesh.ply").string(),
                            PlyEncoding::kBinaryLittleEndian, PlyUnits::kMillimetres).ok());
    ASSERT_TRUE(SaveMeshPly(Millimetres(procedural::MakeCylinder(0.05, 0.16)), (folder_ / "Can-2.ply").string(),
                            PlyEncoding::kBinaryLittleEndian, PlyUnits::kMillimetres).ok());
    RegisterBuiltinFamilies(families_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  void WriteSidecar(const std::string& text) {
    ASSERT_TRUE(WriteFileAtomic((folder_ / "models.yaml").string(), text).ok());
  }
  std::string WriteSpec(const std::string& path) {
    std::string text = kMeshFolderSpec;
    text.replace(text.find("<PATH>"), 6, "\"" + path + "\"");
    const std::string spec = (dir_ / "spec.yaml").string();
    EXPECT_TRUE(WriteFileAtomic(spec, text).ok());
    return spec;
  }
  RunOptions Options(const std::string& out) {
    RunOptions o;
    o.out_root = (dir_ / out).string();
    o.threads = 1;
    o.progress = Progress::Mode::kQuiet;
    return o;
  }
  std::string Table(const std::string& out) {
    auto text = ReadFile((dir_ / out / "own_meshes" / "tables" / "dataset_models.csv").string());
    EXPECT_TRUE(text.ok()) << text.status().message();
    return text.ok() ? *text : "";
  }

  fs::path dir_, folder_;
  FamilyRegistry families_;
};

TEST_F(ClassificationMeshFolderTest, MillimetreFolderWithSidecarClassifiesByTheSidecarsCategories) {
  WriteSidecar(std::string("units: millimetres\n") + kSidecarModels);
  testing::internal::CaptureStderr();
  auto outcome = RunExperiment(WriteSpec(folder_.string()), families_, Options("mm"));
  const std::string err = testing::internal::GetCapturedStderr();
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  EXPECT_EQ(err.find("warning: model"), std::string::npos) << err;
  // Per category (ids sorted): box_a trains, box_a_2 is tested; can_2 trains, tall_can is tested; 2 views each.
  EXPECT_EQ(outcome->planned, 4u);
  EXPECT_EQ(outcome->failed_rows, 0u) << outcome->first_failure;
  auto report = reports::ReadExperimentDir((dir_ / "mm" / "own_meshes").string());
  ASSERT_TRUE(report.ok()) << report.status().message();
  ASSERT_EQ(report->rows.size(), 4u);
  std::set<std::string> models, truths;
  std::string predictions;
  for (const auto& row : report->rows) {
    predictions += row.trial_id + " -> " + row.labels.at("predicted") + "; ";
    models.insert(row.labels.at("model"));
    truths.insert(row.labels.at("truth"));
    EXPECT_EQ(row.trial_id.rfind("model=" + row.labels.at("model") + "/view=", 0), 0u) << row.trial_id;
  }
  EXPECT_EQ(models, (std::set<std::string>{"box_a_2", "tall_can"}));
  EXPECT_EQ(truths, (std::set<std::string>{"box", "can"}));
  // Every test view is classified into one of the sidecar's categories (with one training model per
  // category VFH takes the held-out box for a can: accuracy is not asserted here).
  for (const auto& row : report->rows) {
    EXPECT_EQ(row.status, reports::RowStatus::kOk) << row.message;
    EXPECT_TRUE(truths.count(row.labels.at("predicted"))) << predictions;
  }
  ASSERT_EQ(report->confusion_matrices.size(), 1u);
  EXPECT_EQ(report->confusion_matrices[0].labels.at(0), "box");
  EXPECT_EQ(report->confusion_matrices[0].labels.at(1), "can");
  const std::string table = Table("mm");
  EXPECT_NE(table.find("box a,box_a_2,box,"), std::string::npos) << table;
  EXPECT_NE(table.find("Tall Can,tall_can,can,"), std::string::npos) << table;
  EXPECT_NE(table.find("millimetres,0.001000,0.2000"), std::string::npos) << table;
}

TEST_F(ClassificationMeshFolderTest, MillimetresReadAsDefaultMetresWarnNamingTheModelAndUnits) {
  WriteSidecar(kSidecarModels);
  testing::internal::CaptureStderr();
  auto outcome = RunExperiment(WriteSpec(folder_.string()), families_, Options("m"));
  const std::string err = testing::internal::GetCapturedStderr();
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  EXPECT_NE(err.find("warning: model 'box_a' (" + (folder_ / "Box A.ply").string() +
                     "): largest bounding-box side is 200 m at the default units (metres); it looks like millimetres"
                     " (0.2 m); set 'units: millimetres'"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("warning: model 'tall_can'"), std::string::npos) << err;
  const std::string table = Table("m");
  EXPECT_NE(table.find("looks like millimetres"), std::string::npos) << table;
}

TEST_F(ClassificationMeshFolderTest, EmptyFolderMissingPathAndUnknownSidecarModelAreErrorsBeforeWork) {
  const fs::path empty = dir_ / "empty";
  fs::create_directories(empty);
  auto e = RunExperiment(WriteSpec(empty.string()), families_, Options("bad"));
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.status().message().find("spec.yaml:6:"), std::string::npos) << e.status().message();
  EXPECT_NE(e.status().message().find(empty.string() + ": no mesh files"), std::string::npos) << e.status().message();

  const fs::path missing = dir_ / "no_such_folder";
  auto m = RunExperiment(WriteSpec(missing.string()), families_, Options("bad"));
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.status().message().find(missing.string() + ": mesh folder does not exist"), std::string::npos)
      << m.status().message();

  WriteSidecar(std::string(kSidecarModels) + "  Mug: {category: mug}\n");
  auto u = RunExperiment(WriteSpec(folder_.string()), families_, Options("bad"));
  ASSERT_FALSE(u.ok());
  EXPECT_NE(u.status().message().find((folder_ / "models.yaml").string() + ":6:3: models: 'Mug' is not a model in"),
            std::string::npos)
      << u.status().message();
  EXPECT_FALSE(fs::exists(dir_ / "bad"));
}

TEST_F(ClassificationMeshFolderTest, OneCategoryOrTooFewModelsPerCategoryIsRejected) {
  WriteSidecar("units: millimetres\n");  // every category defaults to its id: four one-model categories
  auto r = RunExperiment(WriteSpec(folder_.string()), families_, Options("bad"));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("every category needs more models than train_instances"), std::string::npos)
      << r.status().message();
  EXPECT_NE(r.status().message().find("category 'box_a' has 1 model(s) (box_a)"), std::string::npos)
      << r.status().message();
}

}  // namespace
}  // namespace perceptbench::experiments
