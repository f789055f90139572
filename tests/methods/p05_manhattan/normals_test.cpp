#include "methods/p05_manhattan/normals.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

#include "datasets/core/check.h"
#include "experiments/evaluators/manhattan_metrics.h"
#include "methods/p05_manhattan/register_p05.h"
#include "renderers/renderer.h"
#include "tests/methods/conformance/manhattan_conformance_data.h"
#include "tests/methods/conformance/sequence_conformance_data.h"

namespace perceptbench::p05 {
namespace {

// A fronto-parallel plane at 2 m with a 20-pixel-wide vertical gap of no return (columns 30..49).
DepthImage PlaneWithGap() {
  DepthImage depth(80, 60, 1, 2.0f);
  for (int v = 0; v < depth.height; ++v) {
    for (int u = 30; u < 50; ++u) depth.at(u, v) = 0.0f;
  }
  return depth;
}

TEST(P05Normals, FillsHolesOnlyAsFarAsTheWindowReaches) {
  const DepthImage depth = PlaneWithGap();
  for (HoleFill fill : {HoleFill::kDiffusion, HoleFill::kInpaint}) {
    const DepthImage filled = FillDepthHoles(depth, fill, 5);
    for (int u = 0; u < depth.width; ++u) {
      const bool in_reach = u < 35 || u >= 45;  // within 5 columns of known depth
      EXPECT_EQ(filled.at(u, 30) > 0.0f, in_reach) << "column " << u;
      if (in_reach) EXPECT_NEAR(filled.at(u, 30), 2.0f, 3e-3) << "column " << u;  // inpaint: millimetre steps
    }
  }
  EXPECT_EQ(FillDepthHoles(depth, HoleFill::kNone, 5).data, depth.data);
}

TEST(P05Normals, FilledPixelsStayOutOfTheGrid) {
  const DepthImage depth = PlaneWithGap();
  const CameraIntrinsics k = CameraIntrinsics::KinectV1(80, 60);
  StageTimes times;
  Result<OrientedGrid> grid = EstimateIntegralNormals(depth, k, NormalParams(), &times);
  ASSERT_TRUE(grid.ok()) << grid.status().message();
  EXPECT_TRUE(times.Has("hole_fill") && times.Has("normals"));
  int normals = 0;
  for (int v = 0; v < 60; ++v) {
    for (int u = 0; u < 80; ++u) {
      const size_t i = size_t(v) * 80 + u;
      const bool hole = u >= 30 && u < 50;
      EXPECT_EQ(grid.value().points[i].allFinite(), !hole) << u << "," << v;
      if (grid.value().normals[i].allFinite()) {
        ++normals;
        EXPECT_GT(-grid.value().normals[i].z(), std::cos(1.0 * 3.14159265 / 180)) << "faces the camera";
      }
    }
  }
  EXPECT_GT(normals, 1000);
  CameraIntrinsics other = k;
  other.width = 81;
  EXPECT_FALSE(EstimateIntegralNormals(depth, other, NormalParams(), nullptr).ok());
  EXPECT_FALSE(EstimateIntegralNormals(DepthImage(), k, NormalParams(), nullptr).ok());
}

// Truth labels from the renderer's exact normals and the true rotation; "planar" pixels are those
// whose whole normal window ((window + 1)^2 pixels, inside the image) carries one truth label.
std::vector<bool> PlanarPixels(const std::vector<ManhattanLabel>& truth, int width, int height, int half) {
  std::vector<bool> planar(truth.size(), false);
  for (int v = half; v < height - half; ++v) {
    for (int u = half; u < width - half; ++u) {
      const ManhattanLabel l = truth[size_t(v) * width + u];
      bool same = l != ManhattanLabel::kNone;
      for (int dv = -half; dv <= half && same; ++dv) {
        for (int du = -half; du <= half && same; ++du) same = truth[size_t(v + dv) * width + u + du] == l;
      }
      planar[size_t(v) * width + u] = same;
    }
  }
  return planar;
}

// The conformance room's planes mesh on an OSMesa renderer, rendered with exact normals.
struct RenderedRoom {
  std::unique_ptr<Renderer> renderer;
  MeshHandle mesh = -1;
  static RenderedRoom Make() {
    setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);
    RenderedRoom room;
    auto renderer = CreateOffscreenRenderer();
    PB_CHECK(renderer.ok()) << renderer.status().message();
    room.renderer = std::move(renderer).value();
    auto mesh = room.renderer->Upload(testing::RoomPlanesMesh(testing::ConformanceRoom()));
    PB_CHECK(mesh.ok()) << mesh.status().message();
    room.mesh = mesh.value();
    return room;
  }
  RenderedView View(const CameraIntrinsics& k, const Pose& T_world_camera) {
    RenderOptions options;
    options.rgb = false;
    options.mask = false;
    options.normals = true;
    auto view = renderer->Render(k, T_world_camera, {RenderItem{mesh, Pose::Identity(), 1}}, options);
    PB_CHECK(view.ok()) << view.status().message();
    return std::move(view).value();
  }
};

// Through a full turn in 15-degree steps (160 x 120 renders, integral-image normals), each frame given
// the previous estimate: the frame within 2 degrees, Z up, and the axes keep their names (the same
// symmetry against the truth throughout), so a wall keeps its label.
TEST(P05Normals, LabelsStableThroughRendered360Turn) {
  RenderedRoom room = RenderedRoom::Make();
  const CameraIntrinsics k = CameraIntrinsics::KinectV1(160, 120);
  auto estimator = BuiltinManhattanRegistry().Create("p05_manhattan_msac", nlohmann::json::object());
  ASSERT_TRUE(estimator.ok());
  ManhattanPrior prior;
  int first_symmetry = -1;
  for (int step = 0; step <= 24; ++step) {
    const Pose view = testing::BasePose(Eigen::Vector3d(2.5, 1.8, step * 15.0 * 3.14159265358979 / 180.0)) *
                      testing::BaseToCamera();
    Result<OrientedGrid> grid = EstimateIntegralNormals(room.View(k, view).depth, k, NormalParams(), nullptr);
    ASSERT_TRUE(grid.ok()) << grid.status().message();
    prior.seed = 50 + step;
    const ManhattanResult r = estimator.value()->Estimate(grid.value(), prior);
    ASSERT_TRUE(r.status.ok()) << step << ": " << r.status.message();
    const Eigen::Matrix3d truth = testing::TrueRCamWorld(view);
    const ManhattanError e = ManhattanFrameError(truth, r.R_cam_world);
    EXPECT_LT(e.angle_deg, 2.0) << "step " << step;
    EXPECT_GT(r.R_cam_world.col(2).dot(truth.col(2)), 0.99) << "Z is up at step " << step;
    if (step == 0) first_symmetry = e.symmetry;
    EXPECT_EQ(e.symmetry, first_symmetry) << "axes renamed at step " << step;
    prior.previous_R_cam_world = r.R_cam_world;
  }
}

TEST(P05Normals, LabelsMatchTruthOn95PercentOfPlanarPixels) {
  RenderedRoom room = RenderedRoom::Make();
  const CameraIntrinsics k = CameraIntrinsics::KinectV1(640, 480);
  const Pose view = testing::BasePose(Eigen::Vector3d(1.5, 1.2, 0.4)) * testing::BaseToCamera();
  const RenderedView rendered = room.View(k, view);
  const NormalParams normal_params;
  Result<OrientedGrid> grid = EstimateIntegralNormals(rendered.depth, k, normal_params, nullptr);
  ASSERT_TRUE(grid.ok()) << grid.status().message();

  const Eigen::Matrix3d R_true = testing::TrueRCamWorld(view);
  OrientedGrid exact = grid.value();
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const size_t i = size_t(v) * k.width + u;
      for (int c = 0; c < 3; ++c) exact.normals[i][c] = rendered.normals.at(u, v, c);
      if (!(rendered.depth.at(u, v) > 0)) exact.normals[i].setConstant(std::nanf(""));
    }
  }
  const std::vector<ManhattanLabel> truth = testing::TrueLabels(exact, R_true);
  const std::vector<bool> planar = PlanarPixels(truth, k.width, k.height, int(normal_params.window_px / 2) + 1);

  auto estimator = BuiltinManhattanRegistry().Create("p05_manhattan_msac", nlohmann::json::object());
  ASSERT_TRUE(estimator.ok());
  ManhattanPrior prior;
  prior.seed = 2;
  prior.previous_R_cam_world = R_true;  // names the axes as the truth does
  const ManhattanResult r = estimator.value()->Estimate(grid.value(), prior);
  ASSERT_TRUE(r.status.ok()) << r.status.message();
  EXPECT_LT(ManhattanFrameError(R_true, r.R_cam_world).angle_deg, 1.0);
  size_t planar_count = 0, matched = 0;
  for (size_t i = 0; i < truth.size(); ++i) {
    if (!planar[i]) continue;
    ++planar_count;
    matched += r.labels[i] == truth[i];
  }
  ASSERT_GT(planar_count, truth.size() / 2) << "most of the view is planar interior";
  EXPECT_GE(double(matched), 0.95 * double(planar_count)) << matched << " of " << planar_count;
}

}  // namespace
}  // namespace perceptbench::p05
