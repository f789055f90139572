// The sidecar's symmetries (BOP notation) and affordances: parsing, the change into the loaded model's
// frame (scale, up axis, centring), checked on the loaded mesh's vertices, and the errors at file:line:col.
#include "datasets/mesh_folder/sidecar_annotations.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "datasets/core/atomic_file.h"
#include "datasets/mesh_folder/mesh_folder.h"
#include "datasets/mesh_io/mesh_loader.h"
#include "datasets/procedural/primitives.h"
#include "tests/support/test_support.h"

namespace perceptbench {
namespace {

namespace fs = std::filesystem;

// A model in millimetres whose only proper symmetry is the half turn about its vertical axis: a 60 x 100 x 40
// body (y up) with a 20 mm cube on top, all moved by (10, 50, -5) mm, so the axis is the line x = 10,
// z = -5 of the file frame.
constexpr const char* kHalfTurnAboutFileY = "[-1, 0, 0, 20,  0, 1, 0, 0,  0, 0, -1, -10,  0, 0, 0, 1]";

class SidecarSymmetryTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test_support::FreshTempDir("sidecar_symmetry"); }
  void TearDown() override { fs::remove_all(dir_); }
  void WriteBumpedBox(const fs::path& path) {
    Mesh mesh = procedural::MakeBox(60, 100, 40);
    Mesh bump = procedural::MakeBox(20, 20, 20);
    for (auto& v : bump.vertices) v.y() += 60;
    mesh.Append(bump);
    for (auto& v : mesh.vertices) v += Eigen::Vector3f(10, 50, -5);
    ASSERT_TRUE(SaveMeshPly(mesh, path.string()).ok());
  }
  void Write(const std::string& text) { ASSERT_TRUE(WriteFileAtomic((dir_ / "models.yaml").string(), text).ok()); }
  // The folder's load error ("" when it loads).
  std::string LoadError() {
    auto folder = LoadMeshFolder(dir_.string());
    return folder.ok() ? "" : folder.status().message();
  }
  fs::path dir_;
};

// Largest distance (metres) from T * v to the nearest vertex of `mesh`, over its vertices v.
double LargestVertexMismatch(const Mesh& mesh, const Eigen::Matrix4d& T) {
  double worst = 0;
  for (const auto& v : mesh.vertices) {
    const Eigen::Vector4d moved4 = T * v.cast<double>().homogeneous();
    const Eigen::Vector3d moved = moved4.head<3>();
    double nearest = 1e9;
    for (const auto& w : mesh.vertices) nearest = std::min(nearest, (moved - w.cast<double>()).norm());
    worst = std::max(worst, nearest);
  }
  return worst;
}

TEST_F(SidecarSymmetryTest, SymmetriesAreCarriedIntoTheLoadedFrame) {
  WriteBumpedBox(dir_ / "Bumped.ply");
  Write(std::string("units: millimetres\nmodels:\n  Bumped:\n    up_axis: +y\n    symmetries_discrete:\n      - ") +
        kHalfTurnAboutFileY + "\n    symmetries_continuous:\n      - {axis: [0, 2, 0], offset: [10, 0, -5]}\n" +
        "    affordances: [stackable_onto, graspable]\n");
  auto folder = LoadMeshFolder(dir_.string());
  ASSERT_TRUE(folder.ok()) << folder.status().message();
  const MeshFolderModel& m = folder->models.at(0);
  ASSERT_EQ(m.model.symmetries.size(), 2u);
  const Symmetry& turn = m.model.symmetries[0];
  ASSERT_EQ(turn.kind, Symmetry::Kind::kDiscrete);
  // In the loaded frame (+z up, bounding-box centre at the origin) the half turn is about the z axis.
  const Eigen::Matrix4d expected = Eigen::Vector4d(-1, -1, 1, 1).asDiagonal();
  EXPECT_LT((turn.transform - expected).cwiseAbs().maxCoeff(), 1e-6) << turn.transform;
  EXPECT_LT(LargestVertexMismatch(*m.model.mesh, turn.transform), 1e-6);
  // The file's matrix (translation only scaled to metres) does not map the loaded mesh onto itself.
  Eigen::Matrix4d unconverted = Eigen::Vector4d(-1, 1, -1, 1).asDiagonal();
  unconverted.topRightCorner<3, 1>() = Eigen::Vector3d(0.02, 0, -0.01);
  EXPECT_GT(LargestVertexMismatch(*m.model.mesh, unconverted), 0.01);
  const Symmetry& spin = m.model.symmetries[1];
  ASSERT_EQ(spin.kind, Symmetry::Kind::kContinuous);
  EXPECT_LT((spin.axis - Eigen::Vector3d::UnitZ()).norm(), 1e-6);  // normalized, file +y -> +z (float up-axis rotation)
  EXPECT_LT(spin.offset.head<2>().norm(), 1e-6);                   // a point of the loaded z axis (m)
  EXPECT_EQ(m.affordances, (std::vector<std::string>{"stackable_onto", "graspable"}));
  EXPECT_EQ(m.model.metadata.at("affordances"), "graspable,stackable_onto");
  EXPECT_EQ(DescribeSymmetries(m.model.symmetries), "1 discrete, 1 continuous");
}

TEST_F(SidecarSymmetryTest, NearlyRigidMatrixIsSnappedToARotation) {
  WriteBumpedBox(dir_ / "Bumped.ply");
  Write("models:\n  Bumped:\n    symmetries_discrete:\n      - [-1, 0.0004, 0, 0,  0, 1, 0, 0,  0, 0, -1, 0,  0, 0, 0, 1]\n");
  auto folder = LoadMeshFolder(dir_.string());
  ASSERT_TRUE(folder.ok()) << folder.status().message();
  const Eigen::Matrix3d R = folder->models.at(0).model.symmetries.at(0).transform.topLeftCorner<3, 3>();
  EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
}

TEST_F(SidecarSymmetryTest, BadAnnotationsAreErrorsAtFileLineColumn) {
  WriteBumpedBox(dir_ / "Bumped.ply");
  const std::string file = (dir_ / "models.yaml").string();
  struct Case {
    std::string yaml;
    std::string error;
  };
  const std::string head = "models:\n  Bumped:\n    ";
  for (const Case& c : {
           Case{head + "symmetries_discrete: [[2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1]]\n",
                ":3:27: symmetries_discrete[0]: not a rigid transform"},
           Case{head + "symmetries_discrete: [[1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0]]\n",
                ":3:27: symmetries_discrete[0] (a row-major 4x4 matrix): expected a list of 16 numbers"},
           Case{head + "symmetries_discrete: [[-1, 0, 0, 0, 0, -1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1]]\n",
                ":3:27: symmetries_discrete[0]: not a rigid transform"},  // a reflection: det -1
           Case{head + "symmetries_discrete: {a: 1}\n", ":3:26: symmetries_discrete: expected a list"},
           Case{head + "symmetries_continuous: [{axis: [0, 0, 0]}]\n",
                ":3:36: symmetries_continuous[0].axis: must be non-zero"},
           Case{head + "symmetries_continuous: [{axis: [0, 0, 1], spin: 1}]\n",
                ":3:47: symmetries_continuous[0]: unknown key 'spin'"},
           Case{head + "symmetries_continuous: [{offset: [0, 0, 1]}]\n",
                ":3:29: symmetries_continuous[0]: missing key 'axis'"},
           Case{head + "affordances: [graspable, Pour able]\n", ":3:30: affordances[1]: 'Pour able' is not snake_case"},
           Case{head + "affordances: [graspable, graspable]\n", ":3:30: affordances[1]: 'graspable' listed twice"},
           Case{"symmetries_discrete: []\n", ":1:1: unknown key 'symmetries_discrete'"},  // per model only
       }) {
    Write(c.yaml);
    const std::string error = LoadError();
    EXPECT_EQ(error.rfind(file + c.error, 0), 0u) << c.yaml << " -> " << error;
  }
}

}  // namespace
}  // namespace perceptbench
