// p04 Sec. IV-D, the depth extensions of the edgelet detector:
//  - search regions by depth background subtraction: the pixels of a frame that are closer than the empty
//    scene's depth by more than a threshold, grouped into connected components, each component's box a
//    region whose edgelets are searched on their own ("All edges within the bounding box are considered");
//  - the pose of a detection: the matched training view's segmented cloud turned in-plane by the rotation of
//    the refined affine H' about its centroid ("the in-plane homography is used to rotate the corresponding
//    model's 3D point cloud around its centre of mass"), placed at the depth of the explained scene edgelets
//    ("overlaid on the scene's point cloud with the depth estimated from that of matched scene's points").
// Camera frames: x right, y down, z forward, metres; depth images hold z in metres, 0 = no return.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "datasets/core/camera.h"
#include "datasets/core/image.h"
#include "datasets/core/status.h"
#include "methods/api/object_detector_2d.h"
#include "methods/p04_edgelets/ice.h"

namespace perceptbench::p04 {

struct DepthRegionParams {
  // A pixel is foreground when its depth is closer than the empty scene's by more than this (metres), or
  // the empty scene has no return there. Not given: 3 mm, half the thinnest tool of the stand-in set (the
  // 6 mm wrench lying flat), so the top of every tool on the table stands out of the table's depth; the
  // rendered depth is exact, so no noise margin is added (a Kinect's disparity step at 1.2 m, ~4 mm, would
  // need one).
  double foreground_m = 0.003;
  // Components of fewer pixels are no region. Not given: 100 px, one edgelet_px x edgelet_px square, under a
  // quarter of the smallest tool's image (the 6 x 4 cm block at 1.2 m covers ~450 px at f = 525 px).
  int min_area_px = 100;
  // Pixels added around each component's box. Not given: 5 px, half an edgelet, so a silhouette segment
  // found up to half an edgelet outside the mask keeps its edgelets in the region.
  int margin_px = 5;

  Status Validate() const;
  template <class F>
  void VisitFields(F&& f) {
    f("foreground_m", foreground_m);
    f("min_area_px", min_area_px);
    f("margin_px", margin_px);
  }
};

/// Depth background subtraction's regions with the pixels behind them.
struct DepthRegions {
  std::vector<ImageBox> boxes;
  Image<int> component;  // per pixel: the index in `boxes` of its component, -1 when none (background, dropped)
};

/// The regions of DepthSearchBoxes with each pixel's component (same checks and order).
Result<DepthRegions> DepthSearchRegions(const DepthImage& frame, const DepthImage& background,
                                        const DepthRegionParams& params);

/// The search regions of `frame` against the empty scene's `background` (same size, checked: InvalidInput):
/// the boxes of the 8-connected components of foreground pixels (DepthRegionParams), grown by margin_px and
/// clipped to the image, in order of their components' first pixel (row-major). A frame pixel without a
/// return is never foreground.
Result<std::vector<ImageBox>> DepthSearchBoxes(const DepthImage& frame, const DepthImage& background,
                                               const DepthRegionParams& params);

/// The depth of `depth` at (x, y) (pixel centres at integers): the nearest return within window_px pixels
/// (EdgeletDetectorParams::depth_window_px); nullopt when there is none.
std::optional<double> NearestDepth(const DepthImage& depth, double x, double y, int window_px);

/// The in-plane rotation of H's linear part, radians (that of its closest similarity:
/// atan2(c - b, a + d)).
double InPlaneRotation(const Affine& H);

/// What a training view keeps for the pose (EdgeletDetector, from the view's depth and intrinsics).
struct ViewDepth {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // of the view's segmented cloud, view camera frame
  CameraIntrinsics intrinsics;                         // the view's (crop's) intrinsics
  std::vector<double> edgelet_depth;                   // per view edgelet, NearestDepth; 0 when none
};

/// The view's cloud from its depth (pixels with a return; the view's segmentation) and intrinsics: its
/// centroid and the depth at each of `edgelets`. nullopt when the view has no depth, no intrinsics or no
/// return.
std::optional<ViewDepth> MakeViewDepth(const DepthImage& depth, const std::optional<CameraIntrinsics>& intrinsics,
                                       const std::vector<Edgelet>& edgelets, int window_px);

/// The pose of a detection (Sec. IV-D): the transform taking the matched view's camera frame (its cloud's frame)
/// into the frame's camera: T = Translation(c') * R_z(theta) * Translation(-c), c the view cloud's centroid,
/// theta = InPlaneRotation(H), c' the frame point at H(project(c)) whose depth is c.z shifted by the median depth
/// of the explained frame edgelets minus the median depth of the matched view edgelets (so the view's visible
/// surface lands on the scene's). `matched_view`: view edgelet indices; `explained`: the frame edgelets.
/// nullopt when no explained edgelet has a frame depth or no matched view edgelet a view depth.
std::optional<Pose> PoseFromMatch(const ViewDepth& view, const Affine& H, const std::vector<int>& matched_view,
                                  const std::vector<Edgelet>& explained, const DepthImage& frame_depth,
                                  const CameraIntrinsics& frame_intrinsics, int window_px);

}  // namespace perceptbench::p04
