// WriteTumFolder (tum_folder.h): frames into a temporary sibling folder, renamed into place at the end.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "datasets/image_png.h"
#include "datasets/sequences/tum_files_internal.h"
#include "datasets/trajectories/tum_io.h"

namespace perceptbench {
namespace fs = std::filesystem;
using tum_internal::FormatTimestamp;

namespace {

Status WritePlainFile(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) return IoError(path.string() + ": cannot write");
  return Status::Ok();
}

// Removes the temporary folder unless released (every early return of the writer).
class TempFolder {
 public:
  explicit TempFolder(fs::path path) : path_(std::move(path)) {}
  ~TempFolder() {
    std::error_code ec;
    if (!path_.empty()) fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }
  void Release() { path_.clear(); }

 private:
  fs::path path_;
};

bool SameIntrinsics(const CameraIntrinsics& a, const CameraIntrinsics& b) {
  return a.width == b.width && a.height == b.height && a.fx == b.fx && a.fy == b.fy && a.cx == b.cx && a.cy == b.cy;
}

// One frame's images into rgb/ and depth/ of `tmp`; its list entries appended.
Status WriteFrame(const SequenceFrame& f, const std::string& where, const fs::path& tmp, double units_per_m,
                  std::vector<TumListEntry>* rgb, std::vector<TumListEntry>* depth) {
  const CameraIntrinsics& k = f.intrinsics;
  if (f.depth.empty() || f.rgb.empty()) return InvalidInput(where + ": the TUM layout needs depth and rgb in every frame");
  if (f.depth.width != k.width || f.depth.height != k.height || f.rgb.width != k.width || f.rgb.height != k.height) {
    return InvalidInput(where + ": image sizes differ from the intrinsics' " + std::to_string(k.width) + " x " +
                        std::to_string(k.height));
  }
  const std::string stamp = FormatTimestamp(f.timestamp_s);
  const double file_time = std::strtod(stamp.c_str(), nullptr);
  if (!rgb->empty() && !(file_time > rgb->back().timestamp_s)) {
    return InvalidInput(where + ": timestamp " + stamp + " is not after the previous frame's at 1 microsecond");
  }
  PB_ASSIGN_OR_RETURN(const std::string depth_png, tum_internal::EncodeDepthPng(f.depth, units_per_m));
  PB_ASSIGN_OR_RETURN(const std::string rgb_png, EncodeRgbPng(f.rgb));
  rgb->push_back({file_time, "rgb/" + stamp + ".png"});
  depth->push_back({file_time, "depth/" + stamp + ".png"});
  PB_RETURN_IF_ERROR(WritePlainFile(tmp / rgb->back().file, rgb_png));
  return WritePlainFile(tmp / depth->back().file, depth_png);
}

// The existing `dir` may be replaced when it is empty or holds rgb.txt.
Status CheckReplaceable(const fs::path& dir) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) return Status::Ok();
  if (!fs::is_directory(dir, ec)) return InvalidInput(dir.string() + ": exists and is not a folder");
  if (fs::is_empty(dir, ec) || fs::exists(dir / "rgb.txt", ec)) return Status::Ok();
  return InvalidInput(dir.string() + ": exists and is not a TUM folder (no rgb.txt); remove it or write elsewhere");
}

// Moves the finished `tmp` to `dir`, replacing an existing `dir` (moved aside first, then removed).
Status Publish(TempFolder* tmp, const fs::path& dir) {
  std::error_code ec;
  fs::path aside;
  if (fs::exists(dir, ec)) {
    aside = dir.parent_path() / ("." + dir.filename().string() + ".old." + std::to_string(::getpid()));
    fs::remove_all(aside, ec);
    fs::rename(dir, aside, ec);
    if (ec) return IoError(dir.string() + ": cannot move the old folder aside: " + ec.message());
  }
  fs::rename(tmp->path(), dir, ec);
  if (ec) {
    std::error_code back;
    if (!aside.empty()) fs::rename(aside, dir, back);
    return IoError(dir.string() + ": cannot rename " + tmp->path().string() + " into place: " + ec.message());
  }
  tmp->Release();
  if (!aside.empty()) fs::remove_all(aside, ec);
  return Status::Ok();
}

}  // namespace

Status WriteTumFolder(FrameSource& source, const std::string& dir_text, const TumWriteOptions& options) {
  constexpr double kUnitsPerM = 5000.0;  // the benchmark's depth factor
  if (dir_text.empty()) return InvalidInput("TUM folder: empty output path");
  if (source.size() == 0) return InvalidInput(source.Name() + ": no frames to write");
  fs::path dir = fs::absolute(dir_text).lexically_normal();
  if (dir.filename().empty()) dir = dir.parent_path();  // "out/" names the folder "out"
  PB_RETURN_IF_ERROR(CheckReplaceable(dir));
  std::error_code ec;
  fs::create_directories(dir.parent_path(), ec);
  TempFolder tmp(dir.parent_path() / ("." + dir.filename().string() + ".tmp." + std::to_string(::getpid())));
  fs::remove_all(tmp.path(), ec);
  fs::create_directories(tmp.path() / "rgb", ec);
  fs::create_directories(tmp.path() / "depth", ec);
  if (ec) return IoError(tmp.path().string() + ": cannot create: " + ec.message());
  std::vector<TumListEntry> rgb, depth;
  CameraIntrinsics intrinsics;
  for (size_t i = 0; i < source.size(); ++i) {
    const std::string where = source.Name() + ": frame " + std::to_string(i);
    if (options.stop && options.stop()) return Unavailable(where + ": interrupted, nothing written");
    Result<SequenceFrame> frame = source.Frame(i);
    if (!frame.ok()) return frame.status().WithContext(where);
    if (i == 0) intrinsics = frame->intrinsics;
    if (!SameIntrinsics(intrinsics, frame->intrinsics)) return InvalidInput(where + ": intrinsics differ from frame 0's");
    PB_RETURN_IF_ERROR(WriteFrame(*frame, where, tmp.path(), kUnitsPerM, &rgb, &depth));
    if (options.progress) options.progress(i + 1, source.size());
  }
  const std::string origin = "file: '" + source.Name() + "' (perceptbench)";
  PB_RETURN_IF_ERROR(WritePlainFile(tmp.path() / "rgb.txt", tum_internal::FormatList(rgb, {"color images", origin, "timestamp filename"})));
  PB_RETURN_IF_ERROR(WritePlainFile(tmp.path() / "depth.txt", tum_internal::FormatList(depth, {"depth maps", origin, "timestamp filename"})));
  PB_RETURN_IF_ERROR(WritePlainFile(tmp.path() / "camera.yaml", tum_internal::FormatCameraYaml(intrinsics, kUnitsPerM)));
  if (!source.GroundTruth().empty()) {
    Trajectory truth = source.GroundTruth();
    for (StampedPose& p : truth) p.timestamp_s = std::strtod(FormatTimestamp(p.timestamp_s).c_str(), nullptr);
    PB_RETURN_IF_ERROR(WritePlainFile(tmp.path() / "groundtruth.txt",
                                      "# ground truth trajectory\n# " + origin + "\n" + FormatTumTrajectory(truth)));
  }
  return Publish(&tmp, dir);
}

}  // namespace perceptbench
