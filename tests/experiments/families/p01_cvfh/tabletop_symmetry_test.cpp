// Scoring symmetries of the p01 recognition family. Appearance (declared) symmetries: a model of the
// user's own (a mesh folder whose models.yaml declares a BOP discrete symmetry) is scored up to that
// symmetry: a pose off by the declared half turn is correct (MSSD 0), the same pose of the model without
// the declaration is not. Geometric symmetries (the default, for depth-only methods): the undeclared box
// and the procedural book are boxes, so the half turn is correct for both. VSD of the truth and of a
// shifted pose.
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>

#include "datasets/core/atomic_file.h"
#include "datasets/mesh_folder/mesh_folder.h"
#include "datasets/mesh_io/mesh_loader.h"
#include "datasets/procedural/primitives.h"
#include "experiments/families/p01_cvfh/tabletop_family.h"
#include "experiments/runner/worker_context.h"
#include "tests/support/test_support.h"

namespace perceptbench::experiments::p01 {
namespace {

namespace fs = std::filesystem;

TEST(TabletopSymmetryScoringTest, PoseOffByTheSidecarSymmetryIsCorrect) {
  const fs::path dir = test_support::FreshTempDir("p01_sidecar_symmetry");
  // 90 x 120 x 50 mm boxes in metres lying with +y up in the file: the half turn about the file's y axis
  // (the vertical once loaded) maps them onto themselves.
  for (const char* name : {"symmetric.ply", "plain.ply"}) {
    ASSERT_TRUE(SaveMeshPly(procedural::MakeBox(0.09, 0.12, 0.05), (dir / name).string()).ok());
  }
  ASSERT_TRUE(WriteFileAtomic((dir / "models.yaml").string(),
                              "up_axis: +y\nmodels:\n  symmetric:\n    symmetries_discrete:\n"
                              "      - [-1, 0, 0, 0,  0, 1, 0, 0,  0, 0, -1, 0,  0, 0, 0, 1]\n")
                  .ok());
  auto folder = LoadMeshFolder(dir.string());
  ASSERT_TRUE(folder.ok()) << folder.status().message();
  TabletopParams p;
  p.dataset_kind = "mesh_folder";
  p.folder = std::make_shared<const MeshFolder>(std::move(folder).value());
  p.scoring_symmetries = "appearance";
  auto models = PrepareModels(p, /*seed=*/1);
  ASSERT_TRUE(models.ok()) << models.status().message();
  const PreparedModel& symmetric = FindModel(*models, "symmetric");
  const PreparedModel& plain = FindModel(*models, "plain");
  ASSERT_EQ(symmetric.model.symmetries.size(), 1u);
  EXPECT_TRUE(plain.model.symmetries.empty());

  // True pose: 0.9 m in front of the camera, tilted; the estimate is off by the half turn about +z (model).
  Pose T_true = Pose::Identity();
  T_true.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  T_true.translation() = Eigen::Vector3d(0.05, -0.02, 0.9);
  Pose S = Pose::Identity();
  S.linear() = Eigen::AngleAxisd(test_support::kPi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Pose T_est = T_true * S;
  EXPECT_LT((Pose(symmetric.model.symmetries[0].transform).matrix() - S.matrix()).cwiseAbs().maxCoeff(), 1e-6);
  const double sym_score = MssdOverDiameter(symmetric, T_est, T_true);
  const double plain_score = MssdOverDiameter(plain, T_est, T_true);
  EXPECT_LT(sym_score, 1e-6);
  EXPECT_LE(sym_score, p.correct_mssd_fraction);
  EXPECT_GT(plain_score, 0.5);  // a corner moves 103 mm (the 90 x 50 mm cross-section diagonal) / 158 mm = 0.65
  EXPECT_GT(plain_score, p.correct_mssd_fraction);

  // Geometric symmetries: the plain box is a box too.
  p.scoring_symmetries = "geometric";
  auto geometric = PrepareModels(p, /*seed=*/1);
  ASSERT_TRUE(geometric.ok()) << geometric.status().message();
  EXPECT_EQ(FindModel(*geometric, "plain").scoring_symmetries.size(), 3u);  // the three half turns
  EXPECT_LT(MssdOverDiameter(FindModel(*geometric, "plain"), T_est, T_true), 1e-6);
  fs::remove_all(dir);
}

/// A procedural model set of `categories` with `symmetries` scoring.
std::vector<PreparedModel> ProceduralModels(const std::vector<std::string>& categories, const std::string& symmetries) {
  TabletopParams p;
  p.categories = categories;
  p.scoring_symmetries = symmetries;
  auto models = PrepareModels(p, /*seed=*/1);
  PB_CHECK(models.ok()) << models.status().message();
  return std::move(models).value();
}

TEST(TabletopSymmetryScoringTest, TheBookIsABoxForShapeOnlyScoring) {
  const auto appearance = ProceduralModels({"book", "mug"}, "appearance");
  const auto geometric = ProceduralModels({"book", "mug"}, "geometric");
  const PreparedModel& book_a = FindModel(appearance, "book_00");
  const PreparedModel& book_g = FindModel(geometric, "book_00");
  EXPECT_EQ(book_a.scoring_symmetries.size(), 1u);  // the cover swap
  EXPECT_EQ(book_g.scoring_symmetries.size(), 3u);  // + the other two half turns of a box
  // The mug's handle breaks every half turn: nothing added.
  EXPECT_EQ(FindModel(geometric, "mug_00").scoring_symmetries.size(),
            FindModel(appearance, "mug_00").scoring_symmetries.size());
  // A half turn about each box axis: right in shape (geometric); with the appearance symmetries only the
  // cover swap (about x) is.
  Pose T_true = Pose::Identity();
  T_true.translation() = Eigen::Vector3d(0.0, 0.0, 0.9);
  for (int axis = 0; axis < 3; ++axis) {
    Pose S = Pose::Identity();
    S.linear() = Eigen::AngleAxisd(test_support::kPi, Eigen::Vector3d::Unit(axis)).toRotationMatrix();
    const Eigen::Vector3d c = book_g.model.mesh->Bounds().center().cast<double>();
    S.translation() = c - S.linear() * c;
    EXPECT_LT(MssdOverDiameter(book_g, T_true * S, T_true), 1e-6) << "axis " << axis;
    if (axis != 0) EXPECT_GT(MssdOverDiameter(book_a, T_true * S, T_true), 0.1) << "axis " << axis;
  }
}

TEST(TabletopSymmetryScoringTest, VsdOfTheTruthIsZeroAndOfAShiftedPoseIsLarge) {
  const auto models = ProceduralModels({"mug", "bowl"}, "geometric");
  const PreparedModel& mug = FindModel(models, "mug_00");
  TabletopParams p;
  WorkerContext context(0);
  Pose T_true = Pose::Identity();
  T_true.linear() = Eigen::AngleAxisd(2.0, Eigen::Vector3d::UnitX()).toRotationMatrix();
  T_true.translation() = Eigen::Vector3d(0.02, 0.01, 0.8);
  // The scene's depth: the mug alone at the truth.
  SceneDraw draw;
  draw.view.intrinsics = CameraIntrinsics::KinectV1(320, 240);
  auto renderer = context.GetRenderer();
  ASSERT_TRUE(renderer.ok()) << renderer.status().message();
  auto mesh = context.UploadOnce(mug.model.id, *mug.model.mesh);
  ASSERT_TRUE(mesh.ok());
  RenderOptions options;
  options.rgb = false;
  auto view = renderer.value()->Render(draw.view.intrinsics, T_true.inverse(), {RenderItem{*mesh, Pose::Identity(), 1}},
                                       options);
  ASSERT_TRUE(view.ok()) << view.status().message();
  draw.view.depth = view->depth;
  const auto same = VsdError(mug, T_true, T_true, draw, p, context);
  ASSERT_TRUE(same.ok()) << same.status().message();
  EXPECT_EQ(*same, 0.0);
  Pose T_shifted = T_true;
  T_shifted.translation().x() += 0.05;  // half the mug's diameter sideways
  const auto shifted = VsdError(mug, T_shifted, T_true, draw, p, context);
  ASSERT_TRUE(shifted.ok()) << shifted.status().message();
  EXPECT_GT(*shifted, p.vsd_threshold);
  EXPECT_LE(*shifted, 1.0);
}

}  // namespace
}  // namespace perceptbench::experiments::p01
