// p04 Sec. IV-D (methods/p04_edgelets/depth_regions.h): search regions from depth background subtraction on a
// rendered table-top scene, and the pose of a planted object from its matched view.
#include "methods/p04_edgelets/depth_regions.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <iostream>
#include <vector>

#include "datasets/procedural/cad_library.h"
#include "datasets/scenes/tabletop.h"
#include "methods/p04_edgelets/p04_edgelets.h"
#include "renderers/osmesa/osmesa_renderer.h"
#include "renderers/views/image_truth.h"
#include "tests/methods/p04_edgelets/p04_drawing.h"

namespace perceptbench::p04 {
namespace {

using p04_drawing::P04Drawing;
using p04_drawing::P04Similarity;

bool Covers(const ImageBox& region, const PixelBox& truth) {
  return region.x_min <= truth.u_min && region.y_min <= truth.v_min && region.x_max >= truth.u_max + 1 &&
         region.y_max >= truth.v_max + 1;
}

// Two tools on the rendered table, the empty table's depth as the background: every tool's visible box lies inside
// one region, and every region holds a tool's pixels (no region on the table alone).
TEST(P04DepthRegions, BoxesOfARenderedSceneCoverItsObjects) {
  auto renderer = CreateOsmesaRenderer();
  ASSERT_TRUE(renderer.ok()) << renderer.status().message();
  std::vector<CadModel> models = {procedural::MakeCadModel("wrench", 0, 1).value(),
                                  procedural::MakeCadModel("block", 0, 1).value()};
  TabletopSceneParams sp;
  sp.upright = true;
  sp.camera_tilt_min_deg = 35, sp.camera_tilt_max_deg = 60;
  sp.camera_height_min_m = 1.2, sp.camera_height_max_m = 1.4;
  const Scene scene = MakeTabletopScene(models, sp, 7).value();
  std::vector<RenderItem> items;
  for (size_t i = 0; i < models.size(); ++i) {
    items.push_back({(*renderer)->Upload(*models[i].mesh).value(), scene.objects[i].T_world_obj,
                     scene.objects[i].instance_id});
  }
  const CadModel table = MakeTableModel(sp);
  const RenderItem table_item{(*renderer)->Upload(*table.mesh).value(), scene.supports[0].T_world_obj,
                              scene.supports[0].instance_id};
  const CameraIntrinsics k = CameraIntrinsics::KinectV1(640, 480);
  const Pose& T_world_cam = scene.T_world_cams[0];
  std::vector<RenderItem> all = items;
  all.push_back(table_item);
  const RenderedView frame = (*renderer)->Render(k, T_world_cam, all).value();
  const RenderedView empty = (*renderer)->Render(k, T_world_cam, {table_item}).value();
  const std::vector<ObjectImageTruth> truth = ComputeImageTruth(**renderer, k, T_world_cam, all).value();

  const std::vector<ImageBox> regions = DepthSearchBoxes(frame.depth, empty.depth, DepthRegionParams{}).value();
  ASSERT_FALSE(regions.empty());
  for (size_t i = 0; i < models.size(); ++i) {
    ASSERT_FALSE(truth[i].box_visible.empty()) << models[i].id;
    bool covered = false;
    for (const ImageBox& r : regions) covered = covered || Covers(r, truth[i].box_visible);
    EXPECT_TRUE(covered) << models[i].id;
  }
  for (const ImageBox& r : regions) {
    int object_px = 0;
    for (int v = int(r.y_min); v < int(r.y_max); ++v) {
      for (int u = int(r.x_min); u < int(r.x_max); ++u) {
        for (size_t i = 0; i < models.size(); ++i) object_px += truth[i].mask_visible.at(u, v) != 0;
      }
    }
    EXPECT_GT(object_px, DepthRegionParams{}.min_area_px) << r.x_min << ", " << r.y_min;
  }
}

TEST(P04DepthRegions, FramesOfTwoSizesAreBadInput) {
  const DepthImage a(40, 30, 1, 1.0f), b(40, 20, 1, 1.0f);
  EXPECT_FALSE(DepthSearchBoxes(a, b, DepthRegionParams{}).ok());
  DepthRegionParams bad;
  bad.min_area_px = 0;
  EXPECT_NE(bad.Validate().message().find("min_area_px"), std::string::npos);
}

// The drawn shape as a flat plate at `z_shape` m in front of a wall at `z_wall` m, distractor rectangles at
// `z_rects` m (0: none), under `t`.
DepthImage PlateDepth(int width, int height, const P04Similarity& t, const std::vector<cv::Rect>& rects, float z_shape,
                      float z_rects, float z_wall) {
  cv::Mat depth(height, width, CV_32F, cv::Scalar(z_wall));
  for (const cv::Rect& r : rects) cv::rectangle(depth, r, cv::Scalar(z_rects), cv::FILLED);
  std::vector<cv::Point> poly;
  for (const cv::Point2d& p : p04_drawing::kP04Shape) {
    const cv::Point2d q = t.Apply(p);
    poly.emplace_back(int(std::lround(q.x)), int(std::lround(q.y)));
  }
  cv::fillPoly(depth, std::vector<std::vector<cv::Point>>{poly}, cv::Scalar(z_shape));
  DepthImage out(width, height, 1, 0.0f);
  std::copy(depth.begin<float>(), depth.end<float>(), out.data.begin());
  return out;
}

CameraIntrinsics Centred(int width, int height) {
  CameraIntrinsics k;
  k.width = width, k.height = height, k.fx = k.fy = 525, k.cx = (width - 1) / 2.0, k.cy = (height - 1) / 2.0;
  return k;
}

// A plate at 0.9 m drawn as the one view (its segmented cloud: depth on the plate only), then planted in a scene at
// the same depth under a known in-plane rotation and shift, in front of a wall at 1.2 m with boxes at 1.1 m. The
// regions hold the plate; the detection's pose (view camera -> scene camera) is Translation(t) * R_z(0.5 rad), t from
// the shift back-projected at 0.9 m. Bound: 2 degrees and 5 mm (3 px at 0.9 m; ICE leaves < 1 px).
TEST(P04DepthRegions, PlantedPlateGetsItsPoseFromTheMatchedView) {
  EdgeletDetectorParams params;
  params.view_box = ViewBox::kForeground;
  EdgeletDetector detector{params};
  LabeledSample view{P04Drawing("shape/view", 200, 160, {}, {}), "shape"};
  view.sample.depth = PlateDepth(200, 160, {}, {}, 0.9f, 0, 0);
  view.sample.intrinsics = Centred(200, 160);
  ASSERT_TRUE(detector.Train({view}).ok());

  const P04Similarity warp{0.5, 1.0, 210, 40};
  const std::vector<cv::Rect> rects = {{20, 200, 70, 50}, {300, 220, 60, 30}, {20, 20, 40, 90}};
  Sample scene = P04Drawing("scene", 400, 300, warp, rects);
  scene.seed = 3;
  scene.depth = PlateDepth(400, 300, warp, rects, 0.9f, 1.1f, 1.2f);
  scene.intrinsics = Centred(400, 300);
  const DepthImage wall(400, 300, 1, 1.2f);
  const std::vector<ImageBox> regions = DepthSearchBoxes(scene.depth, wall, DepthRegionParams{}).value();
  ASSERT_EQ(regions.size(), 4u);  // the plate and the three boxes

  EXPECT_TRUE(detector.DetectInRegions(scene, {}).detections.empty());
  const DetectionResult r = detector.DetectInRegions(scene, regions);
  ASSERT_TRUE(r.status.ok()) << r.status.message();
  ASSERT_FALSE(r.detections.empty());
  const Detection2d& d = r.detections.front();
  EXPECT_EQ(d.label, "shape");
  ASSERT_TRUE(d.T_cam_obj.has_value());

  const CameraIntrinsics vk = Centred(200, 160), sk = Centred(400, 300);
  const cv::Point2d shifted = warp.Apply({vk.cx, vk.cy});
  const Eigen::Vector3d t(0.9 * (shifted.x - sk.cx) / 525, 0.9 * (shifted.y - sk.cy) / 525, 0);
  const Pose truth = Eigen::Translation3d(t) * Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ());
  const Eigen::AngleAxisd dr((truth.linear().transpose() * d.T_cam_obj->linear()).eval());
  EXPECT_LT(dr.angle() * 180 / M_PI, 2.0);
  // The plate's centre (view pixel (95, 80)) lands within 5 mm of its true place.
  const Eigen::Vector3d centre(0.9 * (95 - vk.cx) / 525, 0.9 * (80 - vk.cy) / 525, 0.9);
  EXPECT_LT((*d.T_cam_obj * centre - truth * centre).norm(), 0.005);
  std::cout << "rotation error " << dr.angle() * 180 / M_PI << " deg, centre error "
            << (*d.T_cam_obj * centre - truth * centre).norm() * 1000 << " mm\n";
}

// PoseFromMatch alone, with a depth change: the plate's view at 0.9 m, the scene's plate at 0.75 m seen 1.2x larger
// (0.9 / 0.75) and turned by 0.3 rad; the explained edgelets are the view's mapped by H. The pose takes every plate point
// to its back-projection at 0.75 m (a rigid map: same metric size, turned about the optical axis), to rounding.
TEST(P04DepthRegions, PoseFromMatchMovesThePlateToTheSceneDepth) {
  const CameraIntrinsics vk = Centred(200, 160), sk = Centred(400, 300);
  const P04Similarity warp{0.3, 0.9 / 0.75, 150, 20};
  const std::optional<ViewDepth> view = MakeViewDepth(PlateDepth(200, 160, {}, {}, 0.9f, 0, 0), vk,
                                                      {{40, 40, 0}, {150, 45, 0}, {120, 120, 0}, {60, 100, 0}}, 1);
  ASSERT_TRUE(view.has_value());
  Affine h;
  h.a = warp.scale * std::cos(warp.angle), h.b = -warp.scale * std::sin(warp.angle), h.tx = warp.tx;
  h.c = warp.scale * std::sin(warp.angle), h.d = warp.scale * std::cos(warp.angle), h.ty = warp.ty;
  std::vector<Edgelet> explained;
  for (const cv::Point2d& p : {cv::Point2d(40, 40), cv::Point2d(150, 45), cv::Point2d(120, 120), cv::Point2d(60, 100)}) {
    const cv::Point2d q = warp.Apply(p);
    explained.push_back({q.x, q.y, 0});
  }
  const DepthImage scene = PlateDepth(400, 300, warp, {}, 0.75f, 0, 1.2f);
  const std::optional<Pose> T = PoseFromMatch(*view, h, {0, 1, 2, 3}, explained, scene, sk, 1);
  ASSERT_TRUE(T.has_value());
  for (const cv::Point2d& p : {cv::Point2d(60, 50), cv::Point2d(100, 80), cv::Point2d(140, 110)}) {
    const Eigen::Vector3d in_view(0.9 * (p.x - vk.cx) / 525, 0.9 * (p.y - vk.cy) / 525, 0.9);
    const cv::Point2d q = warp.Apply(p);
    const Eigen::Vector3d truth(0.75 * (q.x - sk.cx) / 525, 0.75 * (q.y - sk.cy) / 525, 0.75);
    EXPECT_LT((*T * in_view - truth).norm(), 1e-6) << p;
  }
  EXPECT_FALSE(PoseFromMatch(*view, h, {0, 1, 2, 3}, explained, DepthImage(400, 300, 1, 0.0f), sk, 1).has_value());
}

TEST(P04DepthRegions, InPlaneRotationOfASimilarity) {
  Affine h;
  h.a = 1.3 * std::cos(0.4), h.b = -1.3 * std::sin(0.4), h.c = 1.3 * std::sin(0.4), h.d = 1.3 * std::cos(0.4);
  EXPECT_NEAR(InPlaneRotation(h), 0.4, 1e-12);
}

}  // namespace
}  // namespace perceptbench::p04
