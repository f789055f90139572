// The p15 database on data the project has never seen: a user's mesh folder in millimetres with a
// models.yaml sidecar (database kind mesh_folder) through a tiny turntable run, and object names that
// are not in the database (a condition's object, a YCB folder name), which must be errors at their
// list element before any work instead of objects silently dropped.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <set>

#include "datasets/core/atomic_file.h"
#include "datasets/mesh_io/mesh_loader.h"
#include "datasets/procedural/primitives.h"
#include "experiments/runner/runner.h"
#include "reports/report_writer.h"
#include "tests/experiments/families/own_data_util.h"

namespace perceptbench::experiments {
namespace {

namespace fs = std::filesystem;
using test_util::Millimetres;

// <PATH>: the mesh folder.
constexpr const char* kOwnTurntable = R"(id: own_turntable
title: own data
task: p15_turntable
paper: {citation: none}
seed: 2
database:
  kind: mesh_folder
  path: <PATH>
  lookalikes: [{base: tall_can, permutation: gbr}]
turntable: {step_deg: 120, radius_m: 0.8, width: 160, height: 120}
protocol: {leave_out: none}
methods:
  - {name: pcl_vfh_nn}
)";

constexpr const char* kOwnNovelViews = R"(id: own_novel
title: own data
task: p15_novel_views
paper: {citation: none}
seed: 4
database:
  procedural: {categories: [can, box], variants: 1}
  ycb: <YCB>
turntable: {step_deg: 90, radius_m: 0.8, width: 160, height: 120}
conditions:
  - {name: first, objects: [can_00, <OBJECT>]}
camera: {width: 320, height: 240, noise: kinect}
methods:
  - {name: pcl_vfh_nn, label: vfh_nn, descriptor: VFH, classifier: NN}
)";

std::string Replace(std::string text, const std::string& key, const std::string& value) {
  return text.replace(text.find(key), key.size(), value);
}

class P15OwnDataTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pb_p15_own_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    RegisterBuiltinFamilies(families_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Write(const std::string& text) {
    const std::string path = (dir_ / "spec.yaml").string();
    EXPECT_TRUE(WriteFileAtomic(path, text).ok());
    return path;
  }
  RunOptions Options(const std::string& out) const {
    RunOptions o;
    o.out_root = (dir_ / out).string();
    o.threads = 2;
    o.progress = Progress::Mode::kQuiet;
    return o;
  }
  fs::path dir_;
  test_util::ScopedDataRoot data_root_;
  FamilyRegistry families_;
};

TEST_F(P15OwnDataTest, MillimetreMeshFolderIsTheTurntableDatabase) {
  const fs::path folder = dir_ / "my objects";
  fs::create_directories(folder);
  ASSERT_TRUE(SaveMeshPly(Millimetres(procedural::MakeCylinder(0.04, 0.16)), (folder / "Tall Can.ply").string(),
                          PlyEncoding::kBinaryLittleEndian, PlyUnits::kMillimetres).ok());
  ASSERT_TRUE(SaveMeshPly(Millimetres(procedural::MakeBox(0.18, 0.12, 0.06)), (folder / "flat-box.ply").string(),
                          PlyEncoding::kBinaryLittleEndian, PlyUnits::kMillimetres).ok());
  ASSERT_TRUE(WriteFileAtomic((folder / "models.yaml").string(), "units: millimetres\n").ok());
  auto outcome = RunExperiment(Write(Replace(kOwnTurntable, "<PATH>", "\"" + folder.string() + "\"")), families_, Options("tt"));
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  EXPECT_EQ(outcome->planned, 3u * 3);  // (flat_box, tall_can, tall_can_gbr) x 3 turntable angles
  EXPECT_EQ(outcome->failed_rows, 0u) << outcome->first_failure;
  auto report = reports::ReadExperimentDir((dir_ / "tt" / "own_turntable").string());
  ASSERT_TRUE(report.ok()) << report.status().message();
  std::set<std::string> truths;
  for (const auto& row : report->rows) truths.insert(row.labels.at("truth"));
  EXPECT_EQ(truths, (std::set<std::string>{"flat_box", "tall_can", "tall_can_gbr"}));
  bool have_table = false;
  for (const auto& t : report->tables) {
    if (t.id == "database") {
      ASSERT_EQ(t.rows.size(), 3u);
      EXPECT_EQ(t.rows[1][1], "mesh_folder:Tall Can");
    }
    if (t.id != "dataset_models") continue;
    have_table = true;
    ASSERT_EQ(t.rows.size(), 2u);
    EXPECT_EQ(t.rows[0][0], "flat-box");
    EXPECT_EQ(t.rows[0][1], "flat_box");
    EXPECT_EQ(t.rows[0][4], "millimetres");
    EXPECT_EQ(t.rows[0][6], "0.1800");  // largest side, metres
  }
  EXPECT_TRUE(have_table);
  double points = 0;
  for (const auto& m : report->metrics) points = m.name == "mean_points_per_view" ? m.value : points;
  EXPECT_GT(points, 50.0);  // at millimetre scale the objects would not be in view
}

TEST_F(P15OwnDataTest, AConditionObjectNotInTheDatabaseIsAnErrorAtItsElementBeforeWork) {
  const std::string text = Replace(Replace(kOwnNovelViews, "<YCB>", "[]"), "<OBJECT>", "box_0");
  auto outcome = RunExperiment(Write(text), families_, Options("typo"));
  ASSERT_FALSE(outcome.ok());
  EXPECT_EQ(outcome.status().code(), StatusCode::kInvalidInput);
  EXPECT_NE(outcome.status().message().find("spec.yaml:11:37: "), std::string::npos) << outcome.status().message();
  EXPECT_NE(outcome.status().message().find("'box_0' is not an object of the database (its objects: can_00, box_00)"),
            std::string::npos)
      << outcome.status().message();
  EXPECT_FALSE(fs::exists(dir_ / "typo"));
}

TEST_F(P15OwnDataTest, AYcbNameNotInThePresentYcbDataIsAnErrorAtItsElement) {
  fs::create_directories(dir_ / "data" / "ycb" / "YcbMustardBottle");
  data_root_.Set((dir_ / "data").string());
  const std::string text = Replace(Replace(kOwnNovelViews, "<YCB>", "[YcbMustardBotle]"), "<OBJECT>", "box_00");
  auto outcome = RunExperiment(Write(text), families_, Options("typo"));
  ASSERT_FALSE(outcome.ok());
  EXPECT_NE(outcome.status().message().find("spec.yaml:8:9: "), std::string::npos) << outcome.status().message();
  EXPECT_NE(outcome.status().message().find("'YcbMustardBotle' is not an object in"), std::string::npos)
      << outcome.status().message();
  EXPECT_FALSE(fs::exists(dir_ / "typo"));
}

}  // namespace
}  // namespace perceptbench::experiments
