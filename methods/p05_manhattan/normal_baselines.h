// p05 Fig. 3's comparison normals, beside the integral-image normals of normals.h, on the same
// organized depth (metres along z, 0 = no return) and in the same OrientedGrid layout (camera frame;
// NaN point and normal where the depth has no return, NaN normal where the method gives none; normals
// unit and flipped towards the camera):
//   kd-tree  pcl::NormalEstimation over every valid point's neighbours within a radius (Fig. 3b: 20 cm)
//            through SerialKdTree (methods/api/serial_kdtree.h), one core;
//   FALS     cv::rgbd::RgbdNormals, method FALS (Badino et al. 2011, the paper's [17], named there as
//            "another way to calculate normal vectors in an efficient way").
// No hole fill: both see the depth as it is (holes are not points).
#pragma once

#include "datasets/core/camera.h"
#include "datasets/core/image.h"
#include "datasets/core/status.h"
#include "methods/api/manhattan_estimator.h"
#include "methods/api/stage_times.h"

namespace perceptbench::p05 {

/// kd-tree normals of radius `radius_m` (> 0); fewer than 3 neighbours leave the normal NaN. `times`
/// (may be null) receives "normals" (the tree's build included). Errors: an empty depth image,
/// intrinsics of another size (kInvalidInput); kInternal if PCL throws.
Result<OrientedGrid> EstimateKdTreeNormals(const DepthImage& depth, const CameraIntrinsics& k, double radius_m,
                                           StageTimes* times);

/// FALS normals over a `window_px` window (1, 3, 5 or 7: what RgbdNormals accepts); NaN where the
/// window holds a pixel without a return. `times` receives "normals". Errors as EstimateKdTreeNormals, and a window RgbdNormals rejects (kInvalidInput).
Result<OrientedGrid> EstimateFalsNormals(const DepthImage& depth, const CameraIntrinsics& k, int window_px,
                                         StageTimes* times);

}  // namespace perceptbench::p05
