// A symmetric model of the user's own (a mesh folder whose models.yaml declares a BOP discrete symmetry)
// is scored by the p01 recognition family up to that symmetry: a pose off by the declared half turn is
// correct (MSSD 0), the same pose of the model without the declaration is not.
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>

#include "datasets/core/atomic_file.h"
#include "datasets/mesh_folder/mesh_folder.h"
#include "datasets/mesh_io/mesh_loader.h"
#include "datasets/procedural/primitives.h"
#include "experiments/families/p01_cvfh/tabletop_family.h"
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
  fs::remove_all(dir);
}

}  // namespace
}  // namespace perceptbench::experiments::p01
