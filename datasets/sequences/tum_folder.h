// The TUM RGB-D benchmark's folder layout (Sturm, Engelhard, Endres, Burgard, Cremers, IROS 2012; the
// benchmark's "File Formats" page), written and read so TUM's tools read our renders and a user's own
// TUM-format recording runs through the same experiments:
//   rgb/<timestamp>.png     640 x 480 (or any size) 8-bit RGB
//   depth/<timestamp>.png   16-bit grey, 5000 units per metre (1 unit = 0.2 mm), 0 = no return
//   rgb.txt, depth.txt      `timestamp filename` per line, '#' comments
//   groundtruth.txt         `timestamp tx ty tz qx qy qz qw` (datasets/trajectories/tum_io.h), optional
//   camera.yaml             optional, ours: the intrinsics (width, height, fx, fy, cx, cy) and
//                           depth_units_per_m; without it TumFolderParams::camera applies
// Timestamps are seconds, written with 6 decimals (TUM's "%.6f"). Depth and rgb are registered
// (pixel (u, v) of one is (u, v) of the other), as the benchmark's images are; lens distortion is
// not modelled (TUM's freiburg1-3 calibrations give it, we use the pinhole part).
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "datasets/core/camera.h"
#include "datasets/core/sequence.h"
#include "datasets/core/status.h"
#include "datasets/core/trajectory.h"

namespace perceptbench {

/// The benchmark's published colour-camera calibrations (File Formats page, "Intrinsic Camera
/// Calibration of the Kinect"), pinhole part, at 640 x 480; kKinectV1 is the ROS default the benchmark
/// recommends for the pre-registered depth images (fx = fy = 525, cx = 319.5, cy = 239.5).
enum class TumCamera { kKinectV1, kFreiburg1, kFreiburg2, kFreiburg3 };
inline std::array<std::pair<TumCamera, const char*>, 4> EnumNames(TumCamera) {
  return {{{TumCamera::kKinectV1, "kinect_v1"}, {TumCamera::kFreiburg1, "freiburg1"},
           {TumCamera::kFreiburg2, "freiburg2"}, {TumCamera::kFreiburg3, "freiburg3"}}};
}
CameraIntrinsics TumCameraIntrinsics(TumCamera camera);

struct TumFolderParams {
  TumCamera camera = TumCamera::kKinectV1;  // used when the folder has no camera.yaml
  double depth_units_per_m = 5000.0;        // the benchmark's depth factor (camera.yaml may override)
  double max_difference_s = 0.02;           // rgb/depth association window, associate.py's default
  Status Validate() const;
  template <class F>
  void VisitFields(F&& f) {
    f("camera", camera);
    f("depth_units_per_m", depth_units_per_m);
    f("max_difference_s", max_difference_s);
  }
};

struct TumWriteOptions {
  /// Called after each frame is written (done, total), e.g. progress on stderr; may be empty.
  std::function<void(size_t, size_t)> progress;
  /// Polled before each frame; returning true abandons the write (nothing is written, the result is
  /// Unavailable "... interrupted"). May be empty.
  std::function<bool()> stop;
};

/// Writes every frame of `source` and its ground truth as a TUM folder at `dir`, atomically: into a
/// temporary sibling folder first, renamed to `dir` when complete, so `dir` is either the whole
/// folder or untouched. An existing `dir` is replaced when it is empty or a TUM folder (has rgb.txt);
/// anything else there is an error. Frames must have depth and rgb of one size and intrinsics, and
/// timestamps at least 1 microsecond apart. The ground truth is written at the frames' 6-decimal
/// timestamps (frame i's pose at frame i's time), with camera.yaml of the frames' intrinsics. Errors:
/// a frame that cannot be produced (its message), depth beyond the 16-bit range is no return (0):
/// 65535 / 5000 = 13.1 m; file errors naming the file.
Status WriteTumFolder(FrameSource& source, const std::string& dir, const TumWriteOptions& options = {});

/// One entry of rgb.txt / depth.txt.
struct TumListEntry {
  double timestamp_s = 0.0;
  std::string file;  // relative to the folder, e.g. "rgb/1305031102.175304.png"
};

/// A TUM folder as a lazy FrameSource: frames are the rgb/depth pairs associated as the benchmark's
/// associate.py does (candidate pairs within max_difference_s by increasing time difference, each
/// image used once), in rgb time order; a frame's timestamp is its rgb image's. Frame(i) reads the two
/// PNGs: a missing file, an unreadable one, a depth PNG that is not 16-bit single channel or images
/// whose size differs from the intrinsics give that frame a failed Result naming the file, and the
/// other frames still read.
///
/// Ground truth: T_world_camera interpolated at each frame's time from groundtruth.txt (linear in
/// translation, slerp in rotation, between the two poses around it; a pose at exactly the frame's time
/// is taken as it is). Frames before the first or after the last ground-truth pose have none:
/// GroundTruth() then holds the covered frames only, at their timestamps (index-aligned with the
/// frames exactly when every frame is covered; the trajectory metrics associate by timestamp), and
/// GroundTruthAt(i) says per frame.
class TumFolderSource : public FrameSource {
 public:
  /// Reads the lists, camera.yaml and groundtruth.txt of `dir`. Errors: NotFound naming the folder or a
  /// missing rgb.txt / depth.txt; InvalidInput "<file>:<line>: ..." for a malformed list, camera.yaml
  /// or groundtruth.txt line; InvalidInput naming the folder when no frames associate.
  static Result<std::unique_ptr<TumFolderSource>> Open(const std::string& dir, const TumFolderParams& params = {});

  std::string Name() const override { return name_; }
  size_t size() const override { return frames_.size(); }
  Result<SequenceFrame> Frame(size_t i) override;
  const Trajectory& GroundTruth() const override { return ground_truth_; }

  /// T_world_camera at frame i's time, or nullopt when groundtruth.txt is absent or does not cover it.
  std::optional<Pose> GroundTruthAt(size_t i) const;
  const std::string& dir() const { return dir_; }
  const CameraIntrinsics& intrinsics() const { return intrinsics_; }
  double depth_units_per_m() const { return depth_units_per_m_; }
  /// The associated (rgb, depth) entries, in frame order.
  const std::vector<std::pair<TumListEntry, TumListEntry>>& pairs() const { return frames_; }

 private:
  TumFolderSource() = default;
  std::string dir_, name_;
  CameraIntrinsics intrinsics_;
  double depth_units_per_m_ = 5000.0;
  std::vector<std::pair<TumListEntry, TumListEntry>> frames_;
  std::vector<std::optional<StampedPose>> truth_at_;
  Trajectory ground_truth_;
};

/// A TUM folder under the data root (datasets/core/data_root.h, $PERCEPTBENCH_DATA) by its relative
/// path, e.g. "tum/rgbd_dataset_freiburg1_xyz". NotFound names the full path looked for.
Result<std::unique_ptr<TumFolderSource>> OpenTumFolderUnderDataRoot(const std::string& relative,
                                                                    const TumFolderParams& params = {});

}  // namespace perceptbench
