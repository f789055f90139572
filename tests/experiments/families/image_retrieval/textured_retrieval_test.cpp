// The image_retrieval family (experiments/families/image_retrieval/textured_retrieval.h) end to end on
// tiny specs: procedural products ranked by both SIFT retrievers, and a user's folder of textured OBJ
// files (mesh_folder), where a missing texture is a flat colour named in the dataset_models row or,
// with `textures: error` in the folder's models.yaml, a planning error naming the texture.
#include "experiments/families/image_retrieval/textured_retrieval.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "datasets/core/atomic_file.h"
#include "datasets/image_png.h"
#include "datasets/procedural/cad_library.h"
#include "datasets/textures/product_texture.h"
#include "experiments/runner/runner.h"
#include "reports/report_writer.h"
#include "tests/support/test_support.h"

namespace perceptbench::experiments {
namespace {

namespace fs = std::filesystem;

std::string IrSpec(const std::string& dataset) {
  return R"(id: tiny_retrieval
title: tiny
task: image_retrieval
paper: {citation: none}
seed: 3
dataset: )" + dataset + R"(
database_views: {kind: icosahedron_vertices, level: 0, radius_m: 0.6}
query_views: {kind: yaw_ring, count: 2, elevation_deg: 20, yaw_offset_deg: 15, radius_m: 0.6}
camera: {width: 320, height: 240}
conditions: {sharp: {}}
query_condition: sharp
top_k: 4
methods:
  - {name: opencv_bf_ratio, label: bf}
  - {name: vocabulary_tree, label: tree, params: {tree: {branching: 4, depth: 3}}}
)";
}

// A textured product box written as OBJ + MTL + PNG into `dir`/<name>/ (the texture left out on request).
void IrWriteProduct(const fs::path& dir, const std::string& name, int variant, bool with_texture) {
  const CadModel box =
      textures::ApplyProductTexture(procedural::MakeCadModel("box", variant, 7).value(), {}, 11 + variant).value();
  const Mesh& m = *box.mesh;
  fs::create_directories(dir / name);
  std::ofstream obj(dir / name / (name + ".obj"));
  obj << "mtllib " << name << ".mtl\nusemtl label\n";
  for (const auto& v : m.vertices) obj << "v " << v.x() << " " << v.y() << " " << v.z() << "\n";
  for (const auto& uv : m.uvs) obj << "vt " << uv.x() << " " << uv.y() << "\n";
  for (const auto& t : m.triangles) obj << "f " << t[0] + 1 << "/" << t[0] + 1 << " " << t[1] + 1 << "/" << t[1] + 1
                                        << " " << t[2] + 1 << "/" << t[2] + 1 << "\n";
  std::ofstream(dir / name / (name + ".mtl")) << "newmtl label\nKd 0.5 0.5 0.5\nmap_Kd label.png\n";
  if (with_texture) std::ofstream(dir / name / "label.png", std::ios::binary) << EncodeRgbPng(*m.texture).value();
}

class ImageRetrievalFamilyTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test_support::FreshTempDir("image_retrieval_family");
    RegisterBuiltinFamilies(families_);
  }
  Result<RunOutcome> Run(const std::string& spec) {
    const std::string path = (dir_ / "spec.yaml").string();
    EXPECT_TRUE(WriteFileAtomic(path, spec).ok());
    RunOptions o;
    o.out_root = (dir_ / "out").string();
    o.threads = 2;
    o.progress = Progress::Mode::kQuiet;
    return RunExperiment(path, families_, o);
  }
  fs::path dir_;
  FamilyRegistry families_;
};

TEST_F(ImageRetrievalFamilyTest, ProductsAreRankedByBothRetrievers) {
  auto outcome = Run(IrSpec("{kind: product_textures, categories: [box, can], instances_per_category: 2}"));
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  EXPECT_EQ(outcome->planned, 8u);  // 4 objects x 2 query views
  EXPECT_EQ(outcome->failed_rows, 0u);
  auto report = reports::ReadExperimentDir((dir_ / "out" / "tiny_retrieval").string());
  ASSERT_TRUE(report.ok()) << report.status().message();
  ASSERT_EQ(report->rows.size(), 16u);
  double bf_top1 = 0;
  for (const auto& row : report->rows) {
    // A truth the query gave evidence for is ranked (top_k = 4 of 4) with AP = 1 / rank; top-1 is 1
    // for a lone best, 1 / n when the truth is among n labels tied at the top, else 0.
    const double rank = row.values.at("truth_rank");
    const double tied = row.values.at("tied_at_top");
    const double ap = row.values.at("average_precision");
    if (ap > 0) {
      EXPECT_EQ(row.values.at("top_k"), 1.0) << row.trial_id;
      EXPECT_NEAR(ap, 1.0 / rank, 1e-9) << row.trial_id;  // results.csv: 10 digits
    }
    EXPECT_NEAR(row.values.at("top1"), ap > 0 && rank <= tied ? 1.0 / tied : 0.0, 1e-9) << row.trial_id;
    EXPECT_EQ(row.labels.at("predicted") == row.labels.at("object"), ap > 0 && rank == 1) << row.trial_id;
    EXPECT_GE(row.timings_ms.at("query"), row.timings_ms.at("search")) << row.trial_id;
    if (row.method == "bf") bf_top1 += row.values.at("top1") / 8;
  }
  EXPECT_GE(bf_top1, 0.5) << "SIFT matching should identify most products (chance: 0.25)";
}

TEST_F(ImageRetrievalFamilyTest, AFolderOfTexturedMeshesNeedsNoCode) {
  const fs::path models = dir_ / "models";
  IrWriteProduct(models, "Cereal", 0, true);
  IrWriteProduct(models, "Tea", 1, true);
  IrWriteProduct(models, "Plain", 2, /*with_texture=*/false);
  const std::string dataset = "{kind: mesh_folder, path: " + models.string() + "}";
  auto outcome = Run(IrSpec(dataset));
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  EXPECT_EQ(outcome->planned, 6u);  // 3 models x 2 query views
  EXPECT_EQ(outcome->failed_rows, 0u);
  auto report = reports::ReadExperimentDir((dir_ / "out" / "tiny_retrieval").string());
  ASSERT_TRUE(report.ok()) << report.status().message();
  for (const auto& row : report->rows) {
    const std::string& object = row.labels.at("object");
    EXPECT_TRUE(object == "cereal" || object == "tea" || object == "plain") << object;
  }
  const std::string models_csv = ReadFile((dir_ / "out" / "tiny_retrieval" / "tables" / "dataset_models.csv").string()).value();
  EXPECT_NE(models_csv.find("label.png' not found; using the diffuse colour"), std::string::npos) << models_csv;
  ASSERT_TRUE(WriteFileAtomic((models / "models.yaml").string(), "textures: error\n").ok());
  const auto strict = Run(IrSpec(dataset));
  ASSERT_FALSE(strict.ok());
  EXPECT_NE(strict.status().message().find("label.png' not found"), std::string::npos) << strict.status().message();
}

}  // namespace
}  // namespace perceptbench::experiments
