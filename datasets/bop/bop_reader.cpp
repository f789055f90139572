#include "datasets/bop/bop_reader.h"

#include <algorithm>
#include <filesystem>

#include "datasets/bop/bop_io_internal.h"

namespace perceptbench {

namespace fs = std::filesystem;
using namespace bop_internal;

Result<BopReader> BopReader::Open(const std::string& dataset_dir, const std::string& split) {
  BopReader r;
  r.dataset_dir_ = dataset_dir;
  r.split_dir_ = (fs::path(dataset_dir) / split).string();
  std::error_code ec;
  if (!fs::is_directory(r.split_dir_, ec)) return NotFound(r.split_dir_ + ": no such BOP split directory");
  for (const auto& e : fs::directory_iterator(r.split_dir_, ec)) {
    const std::string name = e.path().filename().string();
    if (!e.is_directory() || name.size() != 6 || name.find_first_not_of("0123456789") != std::string::npos) continue;
    r.scene_ids_.push_back(std::stoi(name));
  }
  if (ec) return IoError(r.split_dir_ + ": cannot list: " + ec.message());
  if (r.scene_ids_.empty()) return NotFound(r.split_dir_ + ": no scene folders (6-digit names)");
  std::sort(r.scene_ids_.begin(), r.scene_ids_.end());
  return r;
}

Result<BopCameraInfo> BopReader::ReadCamera() const {
  const std::string path = dataset_dir_ + "/camera.json";
  if (!fs::exists(path)) return NotFound(path + ": no such file");
  return ParseCameraJson(path);
}

Result<std::map<int, BopModelInfo>> BopReader::ReadModelsInfo() const {
  return ParseModelsInfoJson(dataset_dir_ + "/models/models_info.json");
}

std::string BopReader::ModelPath(int obj_id) const { return dataset_dir_ + "/models/obj_" + BopId(obj_id) + ".ply"; }

Result<BopScene> BopReader::ReadScene(int scene_id) const {
  BopScene scene;
  scene.scene_id = scene_id;
  scene.dir = split_dir_ + "/" + BopId(scene_id);
  if (!fs::is_directory(scene.dir)) return NotFound(scene.dir + ": no such scene");
  std::optional<BopCameraInfo> camera;
  if (fs::exists(dataset_dir_ + "/camera.json")) {
    PB_ASSIGN_OR_RETURN(BopCameraInfo c, ParseCameraJson(dataset_dir_ + "/camera.json"));
    camera = c;
  }
  PB_ASSIGN_OR_RETURN(scene.images, ParseSceneFiles(scene.dir, camera ? &*camera : nullptr));
  return scene;
}

Result<BopFrame> BopReader::ReadFrame(const BopScene& scene, int im_id, const BopReadOptions& options) const {
  const auto it = scene.images.find(im_id);
  if (it == scene.images.end()) {
    return NotFound(scene.dir + ": scene " + std::to_string(scene.scene_id) + " has no image " + std::to_string(im_id));
  }
  BopFrame f;
  f.scene_id = scene.scene_id;
  f.meta = it->second;
  const std::string im = BopId(im_id);
  auto set_size = [&](int w, int h, const std::string& path) -> Status {
    if (f.meta.intrinsics.width == 0) {
      f.meta.intrinsics.width = w;
      f.meta.intrinsics.height = h;
    } else if (f.meta.intrinsics.width != w || f.meta.intrinsics.height != h) {
      return InvalidInput(path + ": image is " + std::to_string(w) + "x" + std::to_string(h) + ", expected " +
                          std::to_string(f.meta.intrinsics.width) + "x" + std::to_string(f.meta.intrinsics.height));
    }
    return Status::Ok();
  };
  if (options.depth) {
    const std::string path = scene.dir + "/depth/" + im + ".png";
    PB_ASSIGN_OR_RETURN(f.depth, ReadDepthPng(path, f.meta.depth_scale));
    PB_RETURN_IF_ERROR(set_size(f.depth.width, f.depth.height, path));
  }
  if (options.rgb) {
    for (const char* ext : {".png", ".jpg"}) {
      const std::string path = scene.dir + "/rgb/" + im + ext;
      if (!fs::exists(path)) continue;
      PB_ASSIGN_OR_RETURN(f.rgb, ReadRgbImage(path));
      PB_RETURN_IF_ERROR(set_size(f.rgb.width, f.rgb.height, path));
      break;
    }
  }
  auto read_masks = [&](const char* folder, std::vector<MaskImage>* out) -> Status {
    for (size_t k = 0; k < f.meta.gt.size(); ++k) {
      const std::string path = scene.dir + "/" + folder + "/" + im + "_" + BopId(static_cast<int>(k)) + ".png";
      if (!fs::exists(path)) {
        out->clear();  // all or nothing
        return Status::Ok();
      }
      PB_ASSIGN_OR_RETURN(MaskImage m, ReadMaskPng(path));
      PB_RETURN_IF_ERROR(set_size(m.width, m.height, path));
      out->push_back(std::move(m));
    }
    return Status::Ok();
  };
  if (options.masks) PB_RETURN_IF_ERROR(read_masks("mask", &f.masks));
  if (options.masks_visib) PB_RETURN_IF_ERROR(read_masks("mask_visib", &f.masks_visib));
  return f;
}

}  // namespace perceptbench
