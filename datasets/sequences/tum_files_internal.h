// Internal to datasets/sequences: the pieces of the TUM RGB-D folder format (tum_folder.h) that the
// writer and the reader share. OpenCV and yaml-cpp stay in the .cpp files.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "datasets/core/camera.h"
#include "datasets/core/image.h"
#include "datasets/core/status.h"
#include "datasets/core/trajectory.h"
#include "datasets/sequences/tum_folder.h"

namespace perceptbench::tum_internal {

/// "%.6f" of a timestamp (seconds), the benchmark's file-name and list form.
std::string FormatTimestamp(double timestamp_s);

/// An rgb.txt / depth.txt text: `header` as '#' lines, then `timestamp file` per entry.
std::string FormatList(const std::vector<TumListEntry>& entries, const std::vector<std::string>& header);
/// Parses rgb.txt / depth.txt text; '#' and blank lines are skipped. InvalidInput "<where>:<line>: ..."
/// for a line without exactly two columns, a timestamp that is not a finite number or not after the
/// previous line's, or a file name that is absolute or leaves the folder ("..").
Result<std::vector<TumListEntry>> ParseList(const std::string& text, const std::string& where);

/// Index pairs (a, b) with |a_i - b_j| <= max_difference_s, as associate.py picks them: candidates by
/// increasing difference (ties by a, then b), each index used once; sorted by a. Inputs increasing.
std::vector<std::pair<size_t, size_t>> AssociateTimes(const std::vector<double>& a, const std::vector<double>& b,
                                                      double max_difference_s);

/// The pose at time t from a trajectory in increasing time: the stored pose itself (bit for bit) at an
/// exact stamp, else linear translation and slerp rotation between the two poses around t; nullopt
/// outside [first, last] time or for an empty trajectory.
std::optional<StampedPose> InterpolatePose(const Trajectory& trajectory, double t);

/// The 16-bit PNG bytes of a depth image at `units_per_m` (round(z * units)); 0, non-finite and
/// depths beyond 65535 units are written as 0 (no return).
Result<std::string> EncodeDepthPng(const DepthImage& depth, double units_per_m);
/// A 16-bit single-channel depth PNG as metres. NotFound for a missing file; InvalidInput naming the
/// file when it does not decode or is not 16-bit single channel.
Result<DepthImage> ReadDepthPng(const std::string& path, double units_per_m);

/// camera.yaml text: width, height, fx, fy, cx, cy, depth_units_per_m.
std::string FormatCameraYaml(const CameraIntrinsics& intrinsics, double depth_units_per_m);
/// Parses camera.yaml (a map of those keys; fx, fy, cx, cy required, width/height default 640 x 480,
/// depth_units_per_m defaults to `depth_units_per_m`). InvalidInput "<path>:<line>: <key>: ..." for an
/// unknown key, a missing one or a value out of range.
Result<std::pair<CameraIntrinsics, double>> ParseCameraYaml(const std::string& path, double depth_units_per_m);

}  // namespace perceptbench::tum_internal
