// Dataset kind "bop" of the p01 recognition family: the test renders the procedural path's scenes,
// writes them with our BopWriter (models in mm, depth PNG at 0.1 mm, mask_visib, scene_gt and
// scene_camera) and runs the same protocol on the written set through the `bop` kind. Every object
// must score as on the procedural path: same segmentation, same model, same verdicts.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <set>

#include "datasets/bop/bop_writer.h"
#include "datasets/core/atomic_file.h"
#include "experiments/families/p01_cvfh/tabletop_family.h"
#include "experiments/runner/runner.h"
#include "experiments/runner/worker_context.h"
#include "methods/register_builtin.h"
#include "reports/report_writer.h"

namespace perceptbench::experiments {
namespace {

namespace fs = std::filesystem;

constexpr const char* kPipeline = R"(train_views: {kind: icosahedron_vertices, level: 0, radius_m: 1.0}
segmentation: {min_cluster_points: 40}
methods:
  - {name: pcl_vfh_nn_pose, label: vfh, params: {max_hypotheses: 3}}
  - {name: p01_cvfh, label: cvfh}
)";

std::string ProceduralSpec() {
  return std::string(R"(id: tiny_procedural
title: tiny
task: p01_tabletop_recognition
paper: {citation: none}
seed: 5
dataset: {kind: procedural, categories: [cylinder, ball, book, open_box, mug, bowl]}
scenes: {objects_per_scene: [2, 3, 3], num_occluders: 1, min_gap_m: 0.03}
camera: {width: 320, height: 240}
noise: {model: kinect}
)") + kPipeline;
}

/// `dataset_keys`: more keys of the dataset block (", objects: [1, 2]").
std::string BopSpec(const std::string& dataset_dir, const std::string& extra = "", const std::string& dataset_keys = "") {
  return R"(id: tiny_bop
title: tiny
task: p01_tabletop_recognition
paper: {citation: none}
seed: 5
dataset: {kind: bop, path: )" + dataset_dir + ", split: test" + dataset_keys + R"(}
)" + extra + kPipeline;
}

class P01BopTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pb_p01_bop_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    RegisterBuiltinFamilies(families_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    EXPECT_TRUE(WriteFileAtomic(path, text).ok());
    return path;
  }
  Result<reports::ExperimentReport> Run(const std::string& path, const std::string& id) {
    RunOptions o;
    o.out_root = (dir_ / "out").string();
    o.threads = 1;
    o.progress = Progress::Mode::kQuiet;
    auto outcome = RunExperiment(path, families_, o);
    if (!outcome.ok()) return outcome.status();
    EXPECT_EQ(outcome->failed_rows, 0u) << outcome->first_failure;
    return reports::ReadExperimentDir((dir_ / "out" / id).string());
  }
  /// Draws every trial's scene as the procedural run does and writes them as BOP scene 1, image k
  /// (trial k); model i of the set is obj_id i + 1. Returns the procedural model id per obj_id.
  std::map<std::string, int> WriteBopFromProcedural(const std::string& spec_path, const std::string& bop_root) {
    auto spec = LoadExperimentSpec(spec_path, RunSize::kFull);
    EXPECT_TRUE(spec.ok()) << spec.status().message();
    Registries registries;
    RegisterBuiltinMethods(registries);
    p01::TabletopParams params;
    EXPECT_TRUE(p01::ReadTabletopParams(*spec, registries, &params).ok());
    auto models = p01::PrepareModels(params, spec->seed);
    EXPECT_TRUE(models.ok()) << models.status().message();
    auto writer = BopWriter::Create(bop_root, "tiny", "test");
    EXPECT_TRUE(writer.ok()) << writer.status().message();
    std::map<std::string, int> obj_of;
    std::vector<CadModel> cad;
    for (const auto& pm : *models) {
      cad.push_back(pm.model);
      obj_of[pm.model.id] = static_cast<int>(cad.size());
    }
    EXPECT_TRUE(writer->AddModels(cad).ok());
    WorkerContext context(0);
    const p01::TrialInputs in{&params, &*models, nullptr, spec->seed};
    const std::vector<p01::TrialPlan> trials = p01::PlanTrials(params, spec->seed);
    for (size_t t = 0; t < trials.size(); ++t) {
      p01::SceneDraw draw;
      EXPECT_TRUE(p01::DrawScene(trials[t], in, context, &draw).ok());
      std::vector<ObjectGroundTruth> gts;
      for (const ObjectInstance& o : draw.scene.objects) {
        ObjectGroundTruth g;
        g.model_id = o.model_id;
        g.obj_id = obj_of.at(o.model_id);
        g.instance_id = o.instance_id;
        g.T_cam_obj = draw.scene.T_world_cams[0].inverse() * o.T_world_obj;
        gts.push_back(g);
      }
      EXPECT_TRUE(writer->AddFrame(1, static_cast<int>(t), draw.view, gts).ok());
    }
    EXPECT_TRUE(writer->Finish().ok());
    return obj_of;
  }
  fs::path dir_;
  FamilyRegistry families_;
};

TEST_F(P01BopTest, BopSetWrittenByOurWriterScoresLikeTheProceduralPath) {
  const std::string procedural_path = Write("procedural.yaml", ProceduralSpec());
  const std::map<std::string, int> obj_of = WriteBopFromProcedural(procedural_path, (dir_ / "bop").string());
  auto procedural = Run(procedural_path, "tiny_procedural");
  ASSERT_TRUE(procedural.ok()) << procedural.status().message();
  auto bop = Run(Write("bop.yaml", BopSpec((dir_ / "bop" / "tiny").string())), "tiny_bop");
  ASSERT_TRUE(bop.ok()) << bop.status().message();

  ASSERT_EQ(procedural->rows.size(), 16u);  // (2 + 3 + 3) objects x 2 methods
  ASSERT_EQ(bop->rows.size(), procedural->rows.size());
  auto bop_id = [&](const std::string& model) {
    return model.front() == '(' ? model : "obj_" + BopId(obj_of.at(model));
  };
  for (size_t i = 0; i < bop->rows.size(); ++i) {
    const reports::ResultRow& a = procedural->rows[i];
    const reports::ResultRow& b = bop->rows[i];
    SCOPED_TRACE(a.trial_id + " / " + b.trial_id + " " + a.method);
    EXPECT_EQ(b.status, reports::RowStatus::kOk) << b.message;
    EXPECT_EQ(b.method, a.method);
    EXPECT_EQ(b.labels.at("model"), bop_id(a.labels.at("model")));
    EXPECT_EQ(b.labels.at("predicted"), bop_id(a.labels.at("predicted")));
    for (const char* exact : {"visible_px", "in_view", "segmentable", "segmented", "clusters_in_scene", "correct",
                              "model_correct", "topn_correct", "hypotheses"}) {
      ASSERT_EQ(b.values.count(exact), a.values.count(exact)) << exact;
      if (a.values.count(exact)) EXPECT_EQ(b.values.at(exact), a.values.at(exact)) << exact;
    }
    // Depth quantised to 0.1 mm and models through mm PLY: the continuous scores agree closely, and so
    // do the point counts, since a point at the plane's 1 cm band or the cluster tolerance may fall
    // either side once quantised (measured: 513 vs 512 cluster points).
    for (const char* close : {"in_frame_fraction", "mssd_over_diameter", "points_above_plane", "cluster_points"}) {
      ASSERT_EQ(b.values.count(close), a.values.count(close)) << close;
      if (a.values.count(close)) EXPECT_NEAR(b.values.at(close), a.values.at(close), 0.01 * std::max(1.0, a.values.at(close))) << close;
    }
  }
  std::map<std::string, double> pm, bm;
  for (const auto& m : procedural->metrics) pm[m.name] = m.value;
  for (const auto& m : bop->metrics) bm[m.name] = m.value;
  for (const char* name : {"recognition_rate/vfh", "recognition_rate/cvfh", "objects/vfh", "objects/cvfh"}) {
    ASSERT_TRUE(pm.count(name) && bm.count(name)) << name;
    EXPECT_EQ(bm.at(name), pm.at(name)) << name;
  }
  EXPECT_GT(bm.at("objects/vfh"), 0);
}

TEST_F(P01BopTest, BopKeysAreCheckedBeforeAnyWork) {
  const std::string procedural_path = Write("procedural.yaml", ProceduralSpec());
  WriteBopFromProcedural(procedural_path, (dir_ / "bop").string());
  const std::string set = (dir_ / "bop" / "tiny").string();
  auto run = [&](const std::string& text) { return Run(Write("bad.yaml", text), "tiny_bop").status(); };
  const Status noise = run(BopSpec(set, "noise: {model: kinect}\n"));
  EXPECT_NE(noise.message().find("noise model must be none"), std::string::npos) << noise.message();
  const Status camera = run(BopSpec(set, "camera: {width: 64, height: 48}\n"));
  EXPECT_NE(camera.message().find("camera.json"), std::string::npos) << camera.message();
  const Status missing = run(BopSpec((dir_ / "nope").string()));
  EXPECT_NE(missing.message().find("no such BOP data set folder"), std::string::npos) << missing.message();
  const Status object = run(BopSpec(set, "", ", objects: [2, 9]"));
  EXPECT_NE(object.message().find("9 is not one of the data set's obj_ids"), std::string::npos) << object.message();
  const Status scenes = run(BopSpec(set, "scenes: {count: 3}\n"));
  EXPECT_NE(scenes.message().find("count"), std::string::npos) << scenes.message();
}

// A subset of the objects: only their instances are scored, the other instances are surfaces outside
// the model set; images without a selected instance are no trials.
TEST_F(P01BopTest, ObjectsAndImagesSelectTheTrials) {
  const std::string procedural_path = Write("procedural.yaml", ProceduralSpec());
  WriteBopFromProcedural(procedural_path, (dir_ / "bop").string());
  const std::string set = (dir_ / "bop" / "tiny").string();
  auto report = Run(Write("subset.yaml", BopSpec(set, "", ", objects: [1, 2, 3], max_images_per_scene: 2")), "tiny_bop");
  ASSERT_TRUE(report.ok()) << report.status().message();
  ASSERT_FALSE(report->rows.empty());
  std::set<std::string> images;
  for (const auto& r : report->rows) {
    const std::string& model = r.labels.at("model");
    EXPECT_TRUE(model == "obj_000001" || model == "obj_000002" || model == "obj_000003") << model;
    images.insert(r.labels.at("scene"));
  }
  EXPECT_LE(images.size(), 2u);
}

}  // namespace
}  // namespace perceptbench::experiments
