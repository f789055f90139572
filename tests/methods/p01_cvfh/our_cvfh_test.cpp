// Regression: pcl::OURCVFHEstimation (PCL 1.13) aborted the process (Eigen "index >= 0 && index <
// size()" in computeRFAndShapeDistribution) on full-size noisy views. Cause: its cluster refinement
// keeps only the points within eps_angle of a smooth region's mean normal; on a ball that leaves a
// cap of 1-2 points, all at the same distance from their centroid, so SGURF's weights
// (max_dist - d_k) sum to 0, the scatter is NaN, the frame is NaN and the shape-distribution bin
// index ceil(13 * NaN) - 1 is negative. ComputeOurCvfh turns the refinement off by default
// (p01 README "OUR-CVFH"). The cloud below is the one that crashed: the procedural ball rendered at
// 640 x 480 from icosahedron (level 1) vertex 26 at 0.8 m, Kinect noise seed 33.
#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>

#include "datasets/procedural/cad_library.h"
#include "methods/api/oriented_cloud.h"
#include "methods/p01_cvfh/pcl_descriptors.h"
#include "renderers/osmesa/osmesa_renderer.h"
#include "renderers/sensors/kinect_model.h"
#include "renderers/views/organized_cloud.h"
#include "renderers/views/view_sampling.h"

namespace perceptbench::p01 {
namespace {

TEST(P01OurCvfhTest, FullSizeNoisyBallViewThatAbortedPclNowGivesSignatures) {
  setenv("LP_NUM_THREADS", "0", 0);
  auto renderer = CreateOsmesaRenderer();
  ASSERT_TRUE(renderer.ok()) << "OSMesa is required: " << renderer.status().message();
  ViewSamplingParams vs;
  vs.kind = ViewKind::kIcosahedronVertices;
  vs.subdivision_level = 1;
  vs.radius_m = 0.8;
  const auto poses = SampleViews(vs);
  ASSERT_TRUE(poses.ok()) << poses.status().message();
  ASSERT_GT(poses.value().size(), 26u);
  const CadModel ball = procedural::MakeCadModel("ball", 0, 1).value();
  const MeshHandle mesh = renderer.value()->Upload(*ball.mesh).value();
  RenderOptions options;
  options.rgb = false;
  options.mask = false;
  const RenderedView clean = renderer.value()
                                 ->Render(CameraIntrinsics::KinectV1(640, 480), poses.value()[26],
                                          {RenderItem{mesh, Pose::Identity(), 1}}, options)
                                 .value();
  const RenderedView noisy = ApplyKinectNoise(clean, KinectNoiseParams{}, 33).value();
  Sample s;
  s.id = "ball_00/vertex_26/noise_33";
  s.cloud = std::make_shared<const pcl::PointCloud<pcl::PointXYZRGB>>(ToOrganizedCloud(noisy));
  const auto cloud = MakeOrientedCloud(s, "p01_our_cvfh", OrientedCloudOptions{}, nullptr);
  ASSERT_TRUE(cloud.ok()) << cloud.status().message();
  EXPECT_GT(cloud.value()->size(), 300u);  // a full-size view (~415 voxels)

  const auto regions = ComputeOurCvfh(*cloud.value(), CvfhOptions{});  // aborts with PCL's cluster refinement on
  ASSERT_TRUE(regions.ok()) << regions.status().message();
  ASSERT_FALSE(regions.value().empty());
  for (const DescriptorRegion& r : regions.value()) {
    ASSERT_EQ(r.histogram.size(), 308u);
    EXPECT_GT(r.centroid.z(), 0.0f);
  }
}

}  // namespace
}  // namespace perceptbench::p01
