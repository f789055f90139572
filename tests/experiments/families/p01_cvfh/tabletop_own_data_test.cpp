// The p01 table-top recognition family on data the project has never seen: a user's mesh folder in
// millimetres with a models.yaml sidecar (dataset kind mesh_folder) through real scenes, renders and
// the pcl_vfh_nn_pose baseline; and the YCB model set without its data, with a typo'd object name and
// with an object's mesh missing, each of which must say so instead of reporting an empty result.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "datasets/core/atomic_file.h"
#include "datasets/mesh_io/mesh_loader.h"
#include "datasets/procedural/primitives.h"
#include "experiments/runner/commands.h"
#include "experiments/runner/runner.h"
#include "reports/report_writer.h"
#include "tests/experiments/families/own_data_util.h"

namespace perceptbench::experiments {
namespace {

namespace fs = std::filesystem;
using test_util::Millimetres;

// The experiment file with <DATASET> replaced by the dataset block.
constexpr const char* kP01OwnDataSpec = R"(id: own_p01
title: own data
task: p01_tabletop_recognition
paper: {citation: none}
seed: 5
dataset: <DATASET>
scenes: {objects_per_scene: [2], num_occluders: 0, min_gap_m: 0.03}
train_views: {kind: icosahedron_vertices, level: 0, radius_m: 1.0}
camera: {width: 320, height: 240}
noise: {model: kinect}
segmentation: {min_cluster_points: 40}
methods:
  - {name: pcl_vfh_nn_pose, label: vfh, params: {max_hypotheses: 3}}
)";

// A 90 x 70 x 50 mm box as OBJ whose material library "box.mtl" is not beside it.
constexpr const char* kObjWithoutMtl = R"(mtllib box.mtl
v -45 -35 -25
v 45 -35 -25
v 45 35 -25
v -45 35 -25
v -45 -35 25
v 45 -35 25
v 45 35 25
v -45 35 25
usemtl cardboard
f 1 3 2
f 1 4 3
f 5 6 7
f 5 7 8
f 1 2 6
f 1 6 5
f 2 3 7
f 2 7 6
f 3 4 8
f 3 8 7
f 4 1 5
f 4 5 8
)";

class P01OwnDataTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pb_p01_own_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    RegisterBuiltinFamilies(families_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string WriteSpec(const std::string& dataset, const fs::path& path) {
    std::string text = kP01OwnDataSpec;
    text.replace(text.find("<DATASET>"), 9, dataset);
    fs::create_directories(path.parent_path());
    EXPECT_TRUE(WriteFileAtomic(path.string(), text).ok());
    return path.string();
  }
  RunOptions Options(const std::string& out) const {
    RunOptions o;
    o.out_root = (dir_ / out).string();
    o.threads = 1;
    o.progress = Progress::Mode::kQuiet;
    return o;
  }
  // A data root holding ycb/<name>/ for every name (with its mesh when `with_mesh`).
  void MakeYcbRoot(const std::vector<std::string>& names, bool with_mesh) {
    for (const auto& n : names) {
      fs::create_directories(dir_ / "data" / "ycb" / n);
      if (with_mesh) {  // a 10 cm tetrahedron
        ASSERT_TRUE(WriteFileAtomic((dir_ / "data" / "ycb" / n / "textured_simple_reoriented.obj").string(),
                                    "v 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nv 0 0 0.1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n")
                        .ok());
      }
    }
    data_root_.Set((dir_ / "data").string());
  }

  fs::path dir_;
  test_util::ScopedDataRoot data_root_;
  FamilyRegistry families_;
};

TEST_F(P01OwnDataTest, MillimetreMeshFolderWithSidecarRunsThroughRecognition) {
  const fs::path folder = dir_ / "Kitchen Meshes";
  fs::create_directories(folder / "Tall Can");
  ASSERT_TRUE(SaveMeshPly(Millimetres(procedural::MakeCylinder(0.04, 0.16)), (folder / "Tall Can" / "mesh.ply").string(),
                          PlyEncoding::kBinaryLittleEndian, PlyUnits::kMillimetres).ok());
  ASSERT_TRUE(WriteFileAtomic((folder / "Cereal-Box.obj").string(), kObjWithoutMtl).ok());
  ASSERT_TRUE(WriteFileAtomic((folder / "models.yaml").string(),
                              "units: millimetres\nmodels:\n  Tall Can: {category: can}\n  Cereal-Box: {category: box}\n")
                  .ok());
  testing::internal::CaptureStderr();
  auto outcome = RunExperiment(WriteSpec("{kind: mesh_folder, path: \"" + folder.string() + "\"}", dir_ / "spec.yaml"),
                               families_, Options("out"));
  const std::string err = testing::internal::GetCapturedStderr();
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  EXPECT_EQ(outcome->failed_rows, 0u) << outcome->first_failure;
  EXPECT_EQ(err.find("looks like millimetres"), std::string::npos) << err;  // units came from the sidecar
  EXPECT_NE(err.find("warning: model 'cereal_box' (" + (folder / "Cereal-Box.obj").string() + "): material library '" +
                     (folder / "box.mtl").string() + "' (mtllib) not found"),
            std::string::npos)
      << err;
  const std::string exp = (dir_ / "out" / "own_p01").string();
  auto report = reports::ReadExperimentDir(exp);
  ASSERT_TRUE(report.ok()) << report.status().message();
  ASSERT_EQ(report->rows.size(), 2u);  // one scene of both objects, one method
  std::set<std::string> models, categories;
  for (const auto& row : report->rows) {
    EXPECT_EQ(row.status, reports::RowStatus::kOk) << row.message;
    models.insert(row.labels.at("model"));
    categories.insert(row.labels.at("category"));
    EXPECT_EQ(row.values.at("segmented"), 1.0) << row.labels.at("model");
  }
  EXPECT_EQ(models, (std::set<std::string>{"cereal_box", "tall_can"}));
  EXPECT_EQ(categories, (std::set<std::string>{"box", "can"}));
  auto table = ReadFile(exp + "/tables/dataset_models.csv");
  ASSERT_TRUE(table.ok()) << table.status().message();
  EXPECT_NE(table->find("Tall Can,tall_can,can,"), std::string::npos) << *table;
  EXPECT_NE(table->find("millimetres,0.001000,0.1600"), std::string::npos) << *table;  // the can is 160 mm tall
  EXPECT_NE(table->find("(mtllib) not found"), std::string::npos) << *table;
  // The warning reaches summary.json's provenance (and the top of report.html).
  auto summary = ReadFile(exp + "/summary.json");
  ASSERT_TRUE(summary.ok());
  const nlohmann::json warnings = nlohmann::json::parse(*summary)["provenance"]["warnings"];
  ASSERT_EQ(warnings.size(), 1u) << warnings.dump();
  EXPECT_NE(warnings[0].get<std::string>().find("box.mtl' (mtllib) not found"), std::string::npos);
}

TEST_F(P01OwnDataTest, AYcbObjectThatIsNotInTheDataIsBadInputAtItsListElementBeforeWork) {
  MakeYcbRoot({"YcbMustardBottle", "YcbTomatoSoupCan"}, true);
  const std::string spec = WriteSpec("\n  kind: ycb\n  objects: [YcbMustardBottle, YcbTomatoSopCan]", dir_ / "spec.yaml");
  auto outcome = RunExperiment(spec, families_, Options("typo"));
  ASSERT_FALSE(outcome.ok());
  EXPECT_EQ(outcome.status().code(), StatusCode::kInvalidInput);
  EXPECT_NE(outcome.status().message().find(spec + ":8:31: "), std::string::npos) << outcome.status().message();
  EXPECT_NE(outcome.status().message().find("'YcbTomatoSopCan' is not an object in " + (dir_ / "data" / "ycb").string() +
                                            " (objects there: YcbMustardBottle, YcbTomatoSoupCan)"),
            std::string::npos)
      << outcome.status().message();
  EXPECT_FALSE(fs::exists(dir_ / "typo"));  // before any work
}

TEST_F(P01OwnDataTest, AMissingMeshInThePresentYcbDataIsAFailedRowNamingIt) {
  MakeYcbRoot({"YcbMustardBottle"}, true);
  MakeYcbRoot({"YcbTomatoSoupCan"}, false);
  auto outcome = RunExperiment(WriteSpec("{kind: ycb, objects: [YcbMustardBottle, YcbTomatoSoupCan]}", dir_ / "spec.yaml"),
                               families_, Options("missing"));
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  EXPECT_EQ(outcome->failed_rows, 1u);
  EXPECT_NE(outcome->first_failure.find("missing input: " +
                                        (dir_ / "data" / "ycb" / "YcbTomatoSoupCan" / "textured_simple_reoriented.obj").string() +
                                        " does not exist"),
            std::string::npos)
      << outcome->first_failure;
}

TEST_F(P01OwnDataTest, WithoutTheRealDataEveryTrialIsSkippedNamedRunFailsRunAllDoesNot) {
  fs::create_directories(dir_ / "empty_root");
  data_root_.Set((dir_ / "empty_root").string());
  const std::string spec =
      WriteSpec("{kind: ycb, objects: [YcbMustardBottle, YcbTomatoSoupCan]}", dir_ / "experiments" / "mine" / "ycb.yaml");
  auto outcome = RunExperiment(spec, families_, Options("absent"));
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  EXPECT_TRUE(outcome->AllSkipped());
  EXPECT_EQ(outcome->failed_rows, 0u);
  EXPECT_NE(outcome->first_skip.find("real data absent: " + (dir_ / "empty_root" / "ycb").string() + " does not exist"),
            std::string::npos)
      << outcome->first_skip;
  // No object scored: the counts are 0 and no rate exists (a rate over 0 objects is not 0 %).
  auto report = reports::ReadExperimentDir((dir_ / "absent" / "own_p01").string());
  ASSERT_TRUE(report.ok()) << report.status().message();
  std::set<std::string> names;
  for (const auto& m : report->metrics) names.insert(m.name);
  EXPECT_TRUE(names.count("objects/vfh"));
  EXPECT_TRUE(names.count("correct_count/vfh"));
  for (const char* rate : {"recognition_rate/vfh", "recognition_pct/vfh", "recognition_ci95_low/vfh",
                           "visual_pct/vfh", "model_rate/vfh", "topn_rate/vfh", "segmented_rate/vfh"}) {
    EXPECT_FALSE(names.count(rate)) << rate;
  }
  bool recognition_table = false;
  for (const auto& t : report->tables) {
    if (t.id != "recognition") continue;
    recognition_table = true;
    ASSERT_EQ(t.rows.size(), 1u);
    EXPECT_EQ(t.rows[0][2], "0");    // objects
    EXPECT_EQ(t.rows[0][3], "n/a");  // rate
  }
  EXPECT_TRUE(recognition_table);

  CliOptions named;
  named.experiments = {spec};
  named.out_root = (dir_ / "named").string();
  named.threads = 1;
  named.progress = "quiet";
  testing::internal::CaptureStderr();
  EXPECT_EQ(CommandRun(named), 1);
  std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("every trial was skipped, nothing measured"), std::string::npos) << err;

  CliOptions all = named;
  all.experiments.clear();
  all.all = true;
  all.experiments_dir = (dir_ / "experiments").string();
  all.out_root = (dir_ / "all").string();
  testing::internal::CaptureStderr();
  testing::internal::CaptureStdout();
  EXPECT_EQ(CommandRun(all), 0);
  testing::internal::GetCapturedStdout();
  err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("skipped (every trial skipped; not a failure of run --all):\n  own_p01: trial scene=01 (vfh): "
                     "real data absent: " + (dir_ / "empty_root" / "ycb").string()),
            std::string::npos)
      << err;
}

// A run plans the file's other sizes to check them, but the data files it reports are the ones its own size
// read: the quick block's mesh folder is not in a full run's provenance.data, and its warning is printed once.
TEST_F(P01OwnDataTest, DataFilesOfTheOtherSizesAreNotReported) {
  for (const char* name : {"default_folder", "quick_folder"}) {
    fs::create_directories(dir_ / name);
    ASSERT_TRUE(SaveMeshPly(procedural::MakeBox(0.09, 0.07, 0.05), (dir_ / name / "box.ply").string()).ok());
    ASSERT_TRUE(SaveMeshPly(procedural::MakeCylinder(0.04, 0.16), (dir_ / name / "can.ply").string()).ok());
    ASSERT_TRUE(WriteFileAtomic((dir_ / name / "cup.obj").string(), kObjWithoutMtl).ok());
  }
  const std::string spec = WriteSpec("{kind: mesh_folder, path: \"" + (dir_ / "default_folder").string() + "\"}",
                                     dir_ / "spec.yaml");
  auto text = ReadFile(spec);
  ASSERT_TRUE(text.ok());
  ASSERT_TRUE(WriteFileAtomic(spec, *text + "quick:\n  dataset: {kind: mesh_folder, path: \"" +
                                        (dir_ / "quick_folder").string() + "\"}\n").ok());
  testing::internal::CaptureStderr();
  auto outcome = RunExperiment(spec, families_, Options("out"));  // full size
  const std::string err = testing::internal::GetCapturedStderr();
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  auto report = reports::ReadExperimentDir((dir_ / "out" / "own_p01").string());
  ASSERT_TRUE(report.ok()) << report.status().message();
  const std::string files = (*report->provenance)["data"]["files"].dump();
  EXPECT_NE(files.find("default_folder/box.ply"), std::string::npos) << files;
  EXPECT_EQ(files.find("quick_folder"), std::string::npos) << files;
  const std::string warning = "material library '" + (dir_ / "default_folder" / "box.mtl").string() + "'";
  ASSERT_NE(err.find(warning), std::string::npos) << err;
  EXPECT_EQ(err.find(warning, err.find(warning) + 1), std::string::npos) << "printed twice:\n" << err;
}

// `merge` of shards whose every trial was skipped exits 1 like a named run, saying nothing was measured.
TEST_F(P01OwnDataTest, MergingShardsWhoseEveryTrialWasSkippedFails) {
  fs::create_directories(dir_ / "empty_root");
  data_root_.Set((dir_ / "empty_root").string());
  const std::string spec = WriteSpec("{kind: ycb, objects: [YcbMustardBottle, YcbTomatoSoupCan]}", dir_ / "spec.yaml");
  auto text = ReadFile(spec);
  ASSERT_TRUE(text.ok());
  std::string two_scenes = *text;  // two scenes, so that there are two shards
  two_scenes.replace(two_scenes.find("objects_per_scene: [2]"), 22, "objects_per_scene: [2, 2]");
  ASSERT_TRUE(WriteFileAtomic(spec, two_scenes).ok());
  for (int i = 0; i < 2; ++i) {
    RunOptions shard = Options("shards");
    shard.shard = {i, 2};
    auto outcome = RunExperiment(spec, families_, shard);
    ASSERT_TRUE(outcome.ok()) << outcome.status().message();
    EXPECT_TRUE(outcome->AllSkipped());
  }
  CliOptions merge;
  merge.merge_inputs = {(dir_ / "shards").string()};
  merge.out_root = (dir_ / "merged").string();
  testing::internal::CaptureStderr();
  EXPECT_EQ(CommandMerge(merge), 1);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("every trial was skipped, nothing measured; the first: trial "), std::string::npos) << err;
}

}  // namespace
}  // namespace perceptbench::experiments
