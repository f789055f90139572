// Internal to datasets/bop: JSON (nlohmann) and image (OpenCV) helpers shared by BopWriter and
// BopReader. Neither library appears in this header.
#pragma once

#include <map>
#include <string>

#include "datasets/bop/bop_types.h"
#include "datasets/core/status.h"

namespace perceptbench::bop_internal {

// ---- JSON files (names and units exactly as BOP specifies; mm on disk, metres in memory) ----
std::string CameraJson(const BopCameraInfo& camera);
Result<BopCameraInfo> ParseCameraJson(const std::string& path);

std::string ModelsInfoJson(const std::map<int, BopModelInfo>& models);
Result<std::map<int, BopModelInfo>> ParseModelsInfoJson(const std::string& path);

std::string SceneCameraJson(const std::map<int, BopImageMeta>& images);
std::string SceneGtJson(const std::map<int, BopImageMeta>& images);
std::string SceneGtInfoJson(const std::map<int, BopImageMeta>& images);
/// Reads scene_camera.json + scene_gt.json (+ scene_gt_info.json if present) of `scene_dir`.
/// `camera` (from camera.json, optional) provides image width/height.
Result<std::map<int, BopImageMeta>> ParseSceneFiles(const std::string& scene_dir, const BopCameraInfo* camera);

// ---- images (written atomically through an in-memory encode) ----
/// uint16 PNG, value = round(depth_m * 1000 / depth_scale_mm); error if a depth does not fit.
Status WriteDepthPng(const std::string& path, const DepthImage& depth_m, double depth_scale_mm);
Result<DepthImage> ReadDepthPng(const std::string& path, double depth_scale_mm);
Status WriteRgbPng(const std::string& path, const RgbImage& rgb);
Result<RgbImage> ReadRgbImage(const std::string& path);  // png or jpg
/// 8-bit PNG, 255 where `mask` equals `value` (value < 0: where mask is nonzero), else 0.
Status WriteMaskPng(const std::string& path, const MaskImage& mask, int value);
Result<MaskImage> ReadMaskPng(const std::string& path);  // 1 where nonzero

}  // namespace perceptbench::bop_internal
