// Writes rendered frames as a BOP data set (layout and units: datasets/bop/bop_types.h), so BOP
// tools can read what we render. Every file is written atomically (temp file + rename).
//
// Images and masks are written as each frame is added; the JSON files (camera.json, per scene
// scene_camera.json / scene_gt.json / scene_gt_info.json, models_info.json) are written by Finish().
// A data set is complete only after Finish() returned ok. If a scene's JSON files already exist
// (an earlier run), their entries are kept and frames added now replace entries with the same im_id.
//
// Not thread-safe: one writer per data set and split, used from one thread.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "datasets/bop/bop_types.h"
#include "datasets/core/rendered_view.h"
#include "datasets/core/status.h"
#include "datasets/scene.h"

namespace perceptbench {

class BopWriter {
 public:
  /// Data set folder `<root_dir>/<dataset_name>`, images under `<split>/` (e.g. "test", "train_pbr").
  /// dataset_name and split must be non-empty single path components.
  static Result<BopWriter> Create(const std::string& root_dir, const std::string& dataset_name,
                                  const std::string& split);

  BopWriter(BopWriter&&) noexcept;
  BopWriter& operator=(BopWriter&&) noexcept;
  ~BopWriter();

  /// Writes models/obj_<i:06d>.ply (millimetres) for models[i - 1] and records its models_info
  /// entry: obj_id = position + 1. Each model needs a valid mesh.
  Status AddModels(const std::vector<CadModel>& models);
  /// Same for one model with an explicit obj_id (>= 1); replaces an earlier model with that id.
  Status AddModel(int obj_id, const CadModel& model);

  /// Sets camera.json; by default it is taken from the first frame added.
  void SetCamera(const BopCameraInfo& camera);

  /// Adds image `im_id` of scene `scene_id`:
  ///  - depth/<im>.png: uint16, value = round(depth_mm / depth_scale_mm); 0 = no return. A depth that
  ///    does not fit in 16 bits is an error (choose a larger depth_scale_mm).
  ///  - rgb/<im>.png when view.rgb is set.
  ///  - mask_visib/<im>_<gt>.png (0/255) from view.mask == gts[gt].instance_id, when view.mask is set.
  ///  - mask/<im>_<gt>.png from amodal_masks[gt] (nonzero = pixel of the object rendered alone),
  ///    when given (size gts.size(), each sized like the image).
  /// scene_gt_info: px_count_visib and bbox_visib from view.mask (else gts[gt].px_count_visib and no
  /// box); px_count_all and bbox_obj from the amodal mask when given, else px_count_all from
  /// gts[gt].px_count_all and bbox_obj from projecting the model's vertices (if the model was added;
  /// else -1s); px_count_valid = silhouette pixels with depth > 0 (without amodal masks:
  /// px_count_all minus visible pixels without depth, exact for noise-free renders).
  /// gts[gt].obj_id must be >= 1 and, once models were added, one of them.
  Status AddFrame(int scene_id, int im_id, const RenderedView& view, const std::vector<ObjectGroundTruth>& gts,
                  double depth_scale_mm = kDefaultBopDepthScaleMm,
                  const std::vector<MaskImage>* amodal_masks = nullptr);

  /// Writes every JSON file. May be called again after more frames were added.
  Status Finish();

  /// `<root_dir>/<dataset_name>`
  const std::string& dataset_dir() const;
  /// `<dataset_dir>/<split>`
  const std::string& split_dir() const;

 private:
  struct State;
  explicit BopWriter(std::unique_ptr<State> state);
  std::unique_ptr<State> s_;
};

}  // namespace perceptbench
