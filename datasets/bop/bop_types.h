// In-memory form of a data set in the BOP layout (thodan/bop_toolkit docs/bop_datasets_format.md,
// summarised in reference/ecosystem.md 1.1).
//
// Units: in memory everything is in metres (project convention); on disk BOP uses millimetres for
// translations, depth (after depth_scale) and models. BopWriter/BopReader convert at the boundary.
// Frames: camera = OpenCV (x right, y down, z forward). A model point p_m is seen at
// p_c = T_cam_obj * p_m, i.e. BOP's cam_R_m2c * p_m + cam_t_m2c.
//
// On-disk layout written and read:
//   <dataset>/camera.json                     {cx, cy, depth_scale, fx, fy, height, width}
//   <dataset>/models/models_info.json         {"<obj_id>": {diameter, min_x.., size_x.., symmetries_*}}
//   <dataset>/models/obj_<OBJID:06d>.ply      mesh in millimetres
//   <dataset>/<split>/<SCENE:06d>/scene_camera.json   {"<im_id>": {cam_K, depth_scale, cam_R_w2c, cam_t_w2c}}
//   <dataset>/<split>/<SCENE:06d>/scene_gt.json       {"<im_id>": [{cam_R_m2c, cam_t_m2c, obj_id}]}
//   <dataset>/<split>/<SCENE:06d>/scene_gt_info.json  {"<im_id>": [{bbox_obj, bbox_visib, px_count_*, visib_fract}]}
//   <dataset>/<split>/<SCENE:06d>/{rgb,depth}/<IM:06d>.png, {mask,mask_visib}/<IM:06d>_<GT:06d>.png
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "datasets/core/camera.h"
#include "datasets/core/image.h"
#include "datasets/mesh.h"

namespace perceptbench {

/// Default depth PNG quantisation: 0.1 mm per unit (BOP's depth_scale multiplies the stored value to
/// give mm). 16 bits then span 0 - 6.5535 m with <= 0.05 mm rounding error, enough for table-top
/// Kinect-like data (0.5 - 4 m); use 1.0 (65.5 m) or more for outdoor scenes.
inline constexpr double kDefaultBopDepthScaleMm = 0.1;

/// camera.json: the nominal sensor of the data set.
struct BopCameraInfo {
  CameraIntrinsics intrinsics;
  double depth_scale = kDefaultBopDepthScaleMm;  // mm per stored depth unit
};

/// One models_info.json entry. Metres in memory; the file stores mm.
struct BopModelInfo {
  int obj_id = 0;
  double diameter_m = 0.0;                          // largest vertex-to-vertex distance
  Eigen::Vector3d min_m = Eigen::Vector3d::Zero();  // bounding box corner (min_x, min_y, min_z)
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero(); // bounding box extent (size_x, size_y, size_z)
  std::vector<Symmetry> symmetries;  // discrete: 4x4 with translation in metres; continuous: axis + offset (m)
};

/// Diameter, bounding box and symmetries of a model, as models_info.json wants them.
/// Requires a non-empty mesh. Diameter is exact (O(n^2) in vertices, see Mesh::Diameter).
BopModelInfo ComputeBopModelInfo(int obj_id, const CadModel& model);

/// One scene_gt.json entry.
struct BopGtInstance {
  int obj_id = 0;
  Pose T_cam_obj = Pose::Identity();  // model -> camera, metres
};

/// One scene_gt_info.json entry. Boxes are (x, y, w, h) in pixels, top-left origin, computed like
/// bop_toolkit's misc.calc_2d_bbox: w = x_max - x_min over the pixels; all -1 when there are none.
struct BopGtInfo {
  std::array<int, 4> bbox_obj{-1, -1, -1, -1};    // full silhouette (may extend past the image)
  std::array<int, 4> bbox_visib{-1, -1, -1, -1};  // visible part
  int px_count_all = 0;    // silhouette pixels of the object rendered alone
  int px_count_valid = 0;  // silhouette pixels with depth > 0 in the frame's depth image
  int px_count_visib = 0;  // visible pixels
  double visib_fract = 0.0;  // px_count_visib / px_count_all (0 when px_count_all = 0)
};

/// Per-image metadata of a scene (scene_camera.json + scene_gt.json + scene_gt_info.json).
struct BopImageMeta {
  int im_id = 0;
  CameraIntrinsics intrinsics;   // cam_K; width/height come from the images (or camera.json)
  double depth_scale = kDefaultBopDepthScaleMm;
  std::optional<Pose> T_world_cam;  // from cam_R_w2c / cam_t_w2c when present
  std::vector<BopGtInstance> gt;
  std::vector<BopGtInfo> gt_info;   // empty when the scene has no scene_gt_info.json
};

struct BopScene {
  int scene_id = 0;
  std::string dir;                      // <dataset>/<split>/<SCENE:06d>
  std::map<int, BopImageMeta> images;   // by im_id
};

/// A frame read back: images converted to the in-memory conventions.
struct BopFrame {
  int scene_id = 0;
  BopImageMeta meta;
  DepthImage depth;   // metres, 0 = no measurement
  RgbImage rgb;       // empty unless read (rgb/ png or jpg)
  std::vector<MaskImage> masks;        // per gt, 1 = object pixel; empty unless requested and present
  std::vector<MaskImage> masks_visib;  // per gt, 1 = visible pixel; empty unless requested and present
};

/// "000012"
std::string BopId(int id);

}  // namespace perceptbench
