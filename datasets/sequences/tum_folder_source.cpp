// TumFolderSource (tum_folder.h): a TUM RGB-D folder read lazily, frame by frame.
#include <filesystem>

#include "datasets/core/atomic_file.h"
#include "datasets/core/data_root.h"
#include "datasets/core/param_checks.h"
#include "datasets/image_png.h"
#include "datasets/sequences/tum_files_internal.h"
#include "datasets/trajectories/tum_io.h"

namespace perceptbench {
namespace fs = std::filesystem;

CameraIntrinsics TumCameraIntrinsics(TumCamera camera) {
  CameraIntrinsics k = CameraIntrinsics::KinectV1(640, 480);  // fx = fy = 525, cx = 319.5, cy = 239.5
  switch (camera) {
    case TumCamera::kKinectV1:
      break;
    case TumCamera::kFreiburg1:
      k.fx = 517.3, k.fy = 516.5, k.cx = 318.6, k.cy = 255.3;
      break;
    case TumCamera::kFreiburg2:
      k.fx = 520.9, k.fy = 521.0, k.cx = 325.1, k.cy = 249.7;
      break;
    case TumCamera::kFreiburg3:
      k.fx = 535.4, k.fy = 539.2, k.cx = 320.1, k.cy = 247.6;
      break;
  }
  return k;
}

Status TumFolderParams::Validate() const {
  PB_RETURN_IF_ERROR(params::RequireGreater("depth_units_per_m", depth_units_per_m, 0.0));
  return params::RequireInRange("max_difference_s", max_difference_s, 0.0, 10.0);
}

namespace {

Result<std::vector<TumListEntry>> ReadList(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    return NotFound(path.string() + ": not found (a TUM RGB-D folder has rgb.txt, depth.txt, rgb/ and depth/)");
  }
  PB_ASSIGN_OR_RETURN(const std::string text, ReadFile(path.string()));
  return tum_internal::ParseList(text, path.string());
}

std::vector<double> Times(const std::vector<TumListEntry>& entries) {
  std::vector<double> t;
  for (const TumListEntry& e : entries) t.push_back(e.timestamp_s);
  return t;
}

}  // namespace

Result<std::unique_ptr<TumFolderSource>> TumFolderSource::Open(const std::string& dir, const TumFolderParams& params) {
  PB_RETURN_IF_ERROR(params.Validate().WithContext("TUM folder params"));
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return NotFound(dir + ": no such folder");
  std::unique_ptr<TumFolderSource> s(new TumFolderSource());
  const fs::path root(dir);
  s->dir_ = dir;
  s->name_ = fs::absolute(root).lexically_normal().filename().string();
  if (s->name_.empty()) s->name_ = fs::absolute(root).lexically_normal().parent_path().filename().string();
  s->intrinsics_ = TumCameraIntrinsics(params.camera);
  s->depth_units_per_m_ = params.depth_units_per_m;
  if (fs::exists(root / "camera.yaml", ec)) {
    PB_ASSIGN_OR_RETURN(const auto camera, tum_internal::ParseCameraYaml((root / "camera.yaml").string(),
                                                                         params.depth_units_per_m));
    s->intrinsics_ = camera.first;
    s->depth_units_per_m_ = camera.second;
  }
  PB_ASSIGN_OR_RETURN(const std::vector<TumListEntry> rgb, ReadList(root / "rgb.txt"));
  PB_ASSIGN_OR_RETURN(const std::vector<TumListEntry> depth, ReadList(root / "depth.txt"));
  for (const auto& [i, j] : tum_internal::AssociateTimes(Times(rgb), Times(depth), params.max_difference_s)) {
    s->frames_.emplace_back(rgb[i], depth[j]);
  }
  if (s->frames_.empty()) {
    return InvalidInput(dir + ": no frames (rgb.txt lists " + std::to_string(rgb.size()) + ", depth.txt " +
                        std::to_string(depth.size()) + ", none associated within " +
                        params::FormatNumber(params.max_difference_s) + " s)");
  }
  s->truth_at_.assign(s->frames_.size(), std::nullopt);
  if (fs::exists(root / "groundtruth.txt", ec)) {
    PB_ASSIGN_OR_RETURN(const Trajectory truth, ReadTumTrajectory((root / "groundtruth.txt").string()));
    for (size_t i = 0; i < s->frames_.size(); ++i) {
      const double t = s->frames_[i].first.timestamp_s;
      s->truth_at_[i] = tum_internal::InterpolatePose(truth, t);
      if (s->truth_at_[i]) s->ground_truth_.push_back(*s->truth_at_[i]);
    }
  }
  return s;
}

std::optional<Pose> TumFolderSource::GroundTruthAt(size_t i) const {
  if (i >= truth_at_.size() || !truth_at_[i]) return std::nullopt;
  return truth_at_[i]->pose();
}

Result<SequenceFrame> TumFolderSource::Frame(size_t i) {
  if (i >= frames_.size()) return InvalidInput(name_ + ": frame " + std::to_string(i) + " out of range");
  const auto& [rgb_entry, depth_entry] = frames_[i];
  SequenceFrame f;
  f.index = i;
  f.timestamp_s = rgb_entry.timestamp_s;
  f.intrinsics = intrinsics_;
  const std::string depth_path = (fs::path(dir_) / depth_entry.file).string();
  const std::string rgb_path = (fs::path(dir_) / rgb_entry.file).string();
  PB_ASSIGN_OR_RETURN(f.depth, tum_internal::ReadDepthPng(depth_path, depth_units_per_m_));
  PB_ASSIGN_OR_RETURN(f.rgb, ReadRgbImageFile(rgb_path));
  const auto size_problem = [&](const std::string& path, int w, int h) {
    return InvalidInput(path + ": " + std::to_string(w) + " x " + std::to_string(h) + " pixels, the intrinsics say " +
                        std::to_string(intrinsics_.width) + " x " + std::to_string(intrinsics_.height) +
                        " (camera.yaml or the camera param)");
  };
  if (f.depth.width != intrinsics_.width || f.depth.height != intrinsics_.height) {
    return size_problem(depth_path, f.depth.width, f.depth.height);
  }
  if (f.rgb.width != intrinsics_.width || f.rgb.height != intrinsics_.height) {
    return size_problem(rgb_path, f.rgb.width, f.rgb.height);
  }
  return f;
}

Result<std::unique_ptr<TumFolderSource>> OpenTumFolderUnderDataRoot(const std::string& relative,
                                                                    const TumFolderParams& params) {
  PB_ASSIGN_OR_RETURN(const std::string dir, FindDataPath(relative));
  return TumFolderSource::Open(dir, params);
}

}  // namespace perceptbench
