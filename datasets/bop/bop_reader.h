// Reads a data set in the BOP layout: ours (BopWriter) or one a user owns (LM, YCB-V, T-LESS, ...).
// Converts to the in-memory conventions (metres, Pose); see datasets/bop/bop_types.h.
//
// Stateless after Open (const methods only, no caches), so one reader may be shared by threads.
// Every malformed file gives a Status naming the file and the JSON key path, e.g.
// ".../000001/scene_gt.json: \"3\"[0].cam_R_m2c: expected an array of 9 numbers".
#pragma once

#include <map>
#include <string>
#include <vector>

#include "datasets/bop/bop_types.h"
#include "datasets/core/status.h"

namespace perceptbench {

struct BopReadOptions {
  bool rgb = true;          // rgb/<im>.png or .jpg (skipped if absent)
  bool depth = true;        // depth/<im>.png (error if absent when requested)
  bool masks = false;       // mask/<im>_<gt>.png (skipped if absent)
  bool masks_visib = false; // mask_visib/<im>_<gt>.png (skipped if absent)
};

class BopReader {
 public:
  /// `dataset_dir` holds camera.json / models/ / <split>/ (camera.json and models/ are optional).
  /// Fails if `<dataset_dir>/<split>` has no scene folders.
  static Result<BopReader> Open(const std::string& dataset_dir, const std::string& split);

  const std::string& dataset_dir() const { return dataset_dir_; }
  const std::string& split_dir() const { return split_dir_; }
  /// Scene ids found (6-digit folder names), ascending.
  const std::vector<int>& scene_ids() const { return scene_ids_; }

  /// camera.json; NotFound when the data set has none.
  Result<BopCameraInfo> ReadCamera() const;
  /// models/models_info.json by obj_id (metres).
  Result<std::map<int, BopModelInfo>> ReadModelsInfo() const;
  /// models/obj_<id:06d>.ply (existence not checked).
  std::string ModelPath(int obj_id) const;

  /// Parses scene_camera.json, scene_gt.json and (if present) scene_gt_info.json of one scene.
  /// Every im_id of scene_gt.json must have a scene_camera.json entry; gt_info, when present, must
  /// have as many entries as gt for each image.
  Result<BopScene> ReadScene(int scene_id) const;
  /// Loads the images of one frame of a scene read with ReadScene.
  Result<BopFrame> ReadFrame(const BopScene& scene, int im_id, const BopReadOptions& options = {}) const;

 private:
  std::string dataset_dir_;
  std::string split_dir_;
  std::vector<int> scene_ids_;
};

}  // namespace perceptbench
