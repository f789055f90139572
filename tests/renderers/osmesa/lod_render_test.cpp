// Levels of detail (datasets/lod/lod_chain.h) rendered through OSMesa: decimated levels halve the
// triangles, the pick follows the projected deviation, and the YCB mustard bottle's 80 training views
// at 150x150 drawn at the picked levels keep depth within 1 mm of the full mesh at the 95th percentile
// of the pixels both renders cover (issue 14's acceptance criterion for LOD).
#include "datasets/lod/lod_chain.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "datasets/procedural/primitives.h"
#include "tests/renderers/osmesa/render_test_util.h"
#include "tests/renderers/osmesa/training_views.h"

namespace perceptbench {
namespace {

TEST(LodChainTest, LevelsHalveTrianglesWithGrowingDeviationAndThePickFollowsDistance) {
  const Mesh sphere = procedural::MakeIcosphere(0.1, 5);  // 20,480 triangles
  const lod::LodChain chain = lod::BuildLodChain(sphere).value();
  ASSERT_EQ(chain.levels.size(), 6u);
  for (size_t i = 1; i < chain.levels.size(); ++i) {
    const double ratio = double(chain.levels[i].triangles.size()) / chain.levels[i - 1].triangles.size();
    EXPECT_NEAR(ratio, 0.5, 0.05) << "level " << i;
    EXPECT_GE(chain.deviation_m[i], chain.deviation_m[i - 1]) << "level " << i;
    EXPECT_TRUE(chain.levels[i].Validate().ok());
    EXPECT_EQ(chain.levels[i].normals.size(), chain.levels[i].vertices.size());
  }
  EXPECT_EQ(chain.deviation_m[0], 0.0);
  EXPECT_GT(chain.deviation_m[5], 0.0);
  EXPECT_LT(chain.deviation_m[5], 0.01);  // 640 triangles still within 1 cm of a 10 cm sphere
  const CameraIntrinsics k = CameraIntrinsics::KinectV1(640, 480);
  auto at = [](double z) {
    Pose T = Pose::Identity();
    T.translation() = Eigen::Vector3d(0, 0, z);
    return T;
  };
  const int near = lod::PickLodLevel(chain, k, at(0.3), 0.5), far = lod::PickLodLevel(chain, k, at(5.0), 0.5);
  EXPECT_LT(near, far);
  EXPECT_EQ(lod::PickLodLevel(chain, k, at(0.05), 0.5), 0);  // the camera inside the bounding sphere
  EXPECT_EQ(lod::PickLodLevel(chain, k, at(1e4), 0.5), 5);
  EXPECT_FALSE(lod::DecimateQuadric(sphere, 1.0).ok());
  lod::LodParams decreasing;
  decreasing.reductions = {0.5, 0.4};
  EXPECT_FALSE(decreasing.Validate().ok());
}

TEST(LodChainTest, MustardTrainingViewsAtPickedLevelsKeepDepthWithinOneMillimetreAtP95) {
  const testing::TrainingViews views = testing::MustardTrainingViews();
  if (!views.error.empty()) GTEST_SKIP() << views.error;
  const lod::LodChain chain = lod::BuildLodChain(views.mesh).value();
  auto renderer = testing::MakeRenderer();
  ASSERT_NE(renderer, nullptr);
  std::vector<MeshHandle> handles;
  for (const Mesh& level : chain.levels) handles.push_back(renderer->Upload(level).value());
  const CameraIntrinsics k = testing::PclWindow(150);
  RenderOptions options;
  options.rgb = false;
  std::vector<float> errors;
  int coarse_views = 0, only_full = 0, only_lod = 0, both = 0;
  for (const Pose& T_world_cam : views.poses) {
    const int level = lod::PickLodLevel(chain, k, T_world_cam.inverse() * views.T_world_obj, lod::kLodMaxErrorPx);
    coarse_views += level > 0;
    const RenderedView full = renderer->Render(k, T_world_cam, {{handles[0], views.T_world_obj, 1}}, options).value();
    const RenderedView lod =
        renderer->Render(k, T_world_cam, {{handles[level], views.T_world_obj, 1}}, options).value();
    for (size_t p = 0; p < full.depth.data.size(); ++p) {
      const float a = full.depth.data[p], b = lod.depth.data[p];
      if (a > 0 && b > 0) {
        errors.push_back(std::abs(a - b));
        ++both;
      }
      only_full += a > 0 && !(b > 0);
      only_lod += b > 0 && !(a > 0);
    }
  }
  EXPECT_EQ(coarse_views, int(views.poses.size()));  // every training view draws a decimated level
  ASSERT_GT(errors.size(), 80u * 1000u);
  std::nth_element(errors.begin(), errors.begin() + errors.size() * 95 / 100, errors.end());
  const float p95 = errors[errors.size() * 95 / 100];
  EXPECT_LE(p95, 1e-3f) << "p95 depth difference " << p95 * 1e3 << " mm";
  // The silhouettes agree too: pixels covered by one render only are a small fraction.
  EXPECT_LT(double(only_full + only_lod) / both, 0.02);
  RecordProperty("p95_depth_error_um", int(p95 * 1e6));
}

}  // namespace
}  // namespace perceptbench
