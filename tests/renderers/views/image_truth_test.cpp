#include "renderers/views/image_truth.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "datasets/procedural/primitives.h"
#include "tests/renderers/osmesa/render_test_util.h"

namespace perceptbench {
namespace {

TEST(ImageTruthTest, InstanceBoxesOfEveryIdInOnePass) {
  MaskImage mask(6, 4, 1, 0);
  mask.at(1, 1) = mask.at(4, 2) = 3;  // id 3 spans columns 1-4, rows 1-2
  mask.at(5, 3) = 2;
  mask.at(0, 0) = 9;  // above max_id: ignored
  const std::vector<PixelBox> boxes = InstanceBoxes(mask, 4);
  ASSERT_EQ(boxes.size(), 5u);
  EXPECT_EQ(boxes[3].u_min, 1);
  EXPECT_EQ(boxes[3].u_max, 4);
  EXPECT_EQ(boxes[3].v_min, 1);
  EXPECT_EQ(boxes[3].v_max, 2);
  EXPECT_EQ(boxes[2].width(), 1);
  EXPECT_EQ(boxes[2].u_min, 5);
  EXPECT_TRUE(boxes[1].empty());
  EXPECT_TRUE(boxes[4].empty());
  EXPECT_EQ(boxes[0].width() * boxes[0].height(), 6 * 4) << "the background around them";
  PixelBox grown;
  grown.Extend(3, 4);
  grown.Extend(1, 7);
  EXPECT_EQ(grown.width(), 3);
  EXPECT_EQ(grown.height(), 4);
}

TEST(ImageTruthTest, MasksGiveHandComputedBoxesAndFraction) {
  MaskImage scene(6, 4, 1, 0), solo(6, 4, 1, 0);
  // Object 3 alone covers columns 1-4 of rows 1-2 (8 px); object 5 hides columns 3-4 of row 2 (2 px).
  for (int v = 1; v <= 2; ++v) {
    for (int u = 1; u <= 4; ++u) solo.at(u, v) = 3, scene.at(u, v) = 3;
  }
  scene.at(3, 2) = scene.at(4, 2) = 5;
  const ObjectImageTruth t = ImageTruthFromMasks(scene, solo, 3);
  EXPECT_EQ(t.px_amodal, 8);
  EXPECT_EQ(t.px_visible, 6);
  EXPECT_DOUBLE_EQ(t.visible_fraction, 0.75);
  EXPECT_EQ(t.box_amodal.u_min, 1);
  EXPECT_EQ(t.box_amodal.u_max, 4);
  EXPECT_EQ(t.box_amodal.v_min, 1);
  EXPECT_EQ(t.box_amodal.v_max, 2);
  EXPECT_EQ(t.box_visible.width(), 4) << "row 1 is still fully visible";
  const ObjectImageTruth absent = ImageTruthFromMasks(scene, MaskImage(6, 4, 1, 0), 9);
  EXPECT_TRUE(absent.box_amodal.empty());
  EXPECT_EQ(absent.visible_fraction, 0);
}

// A 4 m floor (z = 0, world) and a 10 cm cube standing on it, seen by two cameras.
class TwoViewTest : public ::testing::Test {
 protected:
  void SetUp() override {
    renderer_ = testing::MakeRenderer();
    ASSERT_NE(renderer_, nullptr);
    floor_ = renderer_->Upload(procedural::MakePlane(4.0, 4.0)).value();
    cube_mesh_ = procedural::MakeBox(0.1, 0.1, 0.1);
    cube_ = renderer_->Upload(cube_mesh_).value();
    T_world_cube_.translation() = Eigen::Vector3d(0.05, 0.0, 0.05);
    items_ = {{floor_, Pose::Identity(), 1}, {cube_, T_world_cube_, 2}};
    T_world_a_ = LookAt({0.0, -0.6, 0.8}, {0, 0, 0}, {0, 0, 1});
    T_world_b_ = LookAt({0.7, 0.3, 0.6}, {0, 0, 0}, {0, 0, 1});
  }
  RenderedView Render(const Pose& T_world_cam) { return renderer_->Render(k_, T_world_cam, items_, {}).value(); }
  // Whether the segment from camera b's centre to X (world) passes through the cube.
  bool HiddenInB(const Eigen::Vector3d& X) const {
    const Eigen::Vector3d o = T_world_cube_.inverse() * T_world_b_.translation();
    const Eigen::Vector3d x = T_world_cube_.inverse() * X;
    const auto t = testing::RayMesh(cube_mesh_, o, (x - o).normalized());
    return t && *t < (x - o).norm() - 1e-3;
  }
  std::unique_ptr<Renderer> renderer_;
  CameraIntrinsics k_ = CameraIntrinsics::KinectV1(320, 240);
  MeshHandle floor_ = -1, cube_ = -1;
  Mesh cube_mesh_;
  Pose T_world_cube_ = Pose::Identity(), T_world_a_, T_world_b_;
  std::vector<RenderItem> items_;
};

TEST_F(TwoViewTest, ObjectTruthSeesTheCubeOccludeTheFloor) {
  auto truth = ComputeImageTruth(*renderer_, k_, T_world_a_, items_);
  ASSERT_TRUE(truth.ok()) << truth.status().message();
  ASSERT_EQ(truth->size(), 2u);
  const ObjectImageTruth& floor = (*truth)[0];
  const ObjectImageTruth& cube = (*truth)[1];
  EXPECT_EQ(cube.visible_fraction, 1.0) << "nothing is in front of the cube";
  EXPECT_GT(cube.px_visible, 300);
  EXPECT_LT(floor.visible_fraction, 1.0);
  // The floor fills the image; what it loses is what the cube covers, less the cube's pixels over the
  // floor's outside (none here: the floor reaches past every image border).
  EXPECT_EQ(floor.px_amodal, k_.width * k_.height);
  EXPECT_EQ(floor.px_amodal - floor.px_visible, cube.px_visible);
  EXPECT_EQ(floor.box_amodal.width(), k_.width);
  EXPECT_LE(cube.box_visible.width(), cube.box_amodal.width());
}

TEST_F(TwoViewTest, CorrespondencesReprojectAndRespectOcclusion) {
  const RenderedView a = Render(T_world_a_), b = Render(T_world_b_);
  CorrespondenceParams params;
  params.stride = 2;
  auto corr = DepthCorrespondences(a, b, params);
  ASSERT_TRUE(corr.ok()) << corr.status().message();
  ASSERT_GT(corr->size(), 5000u);
  int floor_checked = 0, reprojected = 0, mismatched = 0, tested = 0;
  for (const PixelCorrespondence& c : *corr) {
    // Reprojection: b's surface point at q (inverse depth interpolated bilinearly between the four
    // pixels around q, exact on a plane) maps back onto a's pixel.
    const int u0 = int(std::floor(c.u_b)), v0 = int(std::floor(c.v_b));
    if (u0 >= 0 && v0 >= 0 && u0 + 1 < b.depth.width && v0 + 1 < b.depth.height) {
      const float z00 = b.depth.at(u0, v0), z10 = b.depth.at(u0 + 1, v0), z01 = b.depth.at(u0, v0 + 1),
                  z11 = b.depth.at(u0 + 1, v0 + 1);
      const float lo = std::min({z00, z10, z01, z11}), hi = std::max({z00, z10, z01, z11});
      if (lo > 0 && hi - lo < 0.01f * lo) {  // one surface around q
        const double fu = c.u_b - u0, fv = c.v_b - v0;
        const double inv_z = (1 - fv) * ((1 - fu) / z00 + fu / z10) + fv * ((1 - fu) / z01 + fu / z11);
        const Eigen::Vector3d Xb = T_world_b_ * b.intrinsics.Unproject(c.u_b, c.v_b, 1.0 / inv_z);
        const Eigen::Vector2d back = a.intrinsics.Project(T_world_a_.inverse() * Xb);
        if (c.instance_id == 1) {
          EXPECT_LT((back - Eigen::Vector2d(c.u_a, c.v_a)).norm(), 0.02);
          ++reprojected;
        }
      }
    }
    if (c.instance_id != 1) continue;
    // On the floor: q is exactly where a's pixel ray meets z = 0, projected into b.
    const Eigen::Vector3d o = T_world_a_.translation();
    const Eigen::Vector3d d = T_world_a_.linear() * a.intrinsics.Unproject(c.u_a, c.v_a, 1.0);
    const Eigen::Vector3d X = o - d * (o.z() / d.z());
    const Eigen::Vector2d q = b.intrinsics.Project(T_world_b_.inverse() * X);
    EXPECT_LT((q - Eigen::Vector2d(c.u_b, c.v_b)).norm(), 0.01);
    ++floor_checked;
  }
  EXPECT_GT(floor_checked, 4000);
  EXPECT_GT(reprojected, 3000);
  // Occlusion: every floor pixel of a has a correspondence exactly when its point is inside b's image
  // and not behind the cube (boundary pixels aside).
  std::vector<char> found(size_t(a.depth.width) * a.depth.height, 0);
  for (const PixelCorrespondence& c : *corr) found[size_t(c.v_a) * a.depth.width + c.u_a] = 1;
  int hidden = 0;
  for (int v = 0; v < a.depth.height; v += 2) {
    for (int u = 0; u < a.depth.width; u += 2) {
      if (a.mask.at(u, v) != 1) continue;
      const Eigen::Vector3d X = T_world_a_ * a.intrinsics.Unproject(u, v, a.depth.at(u, v));
      const Eigen::Vector3d Xb = T_world_b_.inverse() * X;
      const Eigen::Vector2d q = b.intrinsics.Project(Xb);
      const bool inside = q.x() > 0.5 && q.y() > 0.5 && q.x() < k_.width - 1.5 && q.y() < k_.height - 1.5;
      if (!inside) continue;
      const bool expected = !HiddenInB(X);
      hidden += !expected;
      mismatched += expected != bool(found[size_t(v) * a.depth.width + u]);
      ++tested;
    }
  }
  EXPECT_GT(hidden, 50) << "the cube hides part of a's floor from b";
  EXPECT_LT(mismatched, 0.01 * tested) << mismatched << " of " << tested;
}

}  // namespace
}  // namespace perceptbench
