// Descriptors as values behind one extractor interface (DESIGN.md "Descriptors are values behind one
// extractor interface"). A classifier that matches descriptors owns an extractor made from its params
// and takes every sample's descriptor through it, so a per-run cache (methods/api/extraction_cache.h)
// can serve the same values without the classifier or the experiment knowing how they are computed.
// PCL-free and JSON-free.
#pragma once

#include <cstddef>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "datasets/core/check.h"
#include "datasets/core/status.h"
#include "methods/api/sample.h"
#include "methods/api/stage_times.h"

namespace perceptbench {

/// Where one descriptor row was computed, for local descriptors (SIFT and friends). Fields the
/// detector does not give stay NaN.
struct Keypoint {
  static constexpr float kUnset = std::numeric_limits<float>::quiet_NaN();
  /// Image position, pixels (x right, y down, origin at the top-left pixel's centre).
  float u = kUnset;
  float v = kUnset;
  /// Position in the sample's sensor frame (camera: x right, y down, z forward), metres.
  float x = kUnset;
  float y = kUnset;
  float z = kUnset;
  /// Detector scale, pixels (cv::KeyPoint::size: the neighbourhood's diameter).
  float scale_px = kUnset;
  /// Orientation, degrees in [0, 360) (cv::KeyPoint::angle).
  float angle_deg = kUnset;
  /// Detector response (cv::KeyPoint::response); larger is stronger.
  float response = kUnset;
};

/// One sample's descriptor: rows() x dims floats, row-major, plus optional keypoints (none, or one per
/// row). A global descriptor (VFH, ESF) is one row; CVFH gives one row per stable region; a SIFT set
/// one row per keypoint. Made once, then shared read-only as DescriptorPtr.
struct Descriptor {
  /// Length of every row (0 for an empty descriptor).
  size_t dims = 0;
  /// rows() * dims values, row i at [i * dims, (i + 1) * dims).
  std::vector<float> values;
  /// Empty, or rows() entries (keypoints[i] belongs to row i).
  std::vector<Keypoint> keypoints;

  size_t rows() const { return dims == 0 ? 0 : values.size() / dims; }
  bool empty() const { return values.empty(); }
  /// Row i (REQUIRES i < rows(), checked).
  const float* row(size_t i) const {
    PB_CHECK(i < rows()) << "descriptor row " << i << " of " << rows();
    return values.data() + i * dims;
  }
  /// Row i as a vector (a copy).
  std::vector<float> RowVector(size_t i) const { return std::vector<float>(row(i), row(i) + dims); }
  /// Every row as a vector (copies).
  std::vector<std::vector<float>> ToRows() const {
    std::vector<std::vector<float>> out;
    out.reserve(rows());
    for (size_t i = 0; i < rows(); ++i) out.push_back(RowVector(i));
    return out;
  }
  /// Appends a row; the first row sets dims. REQUIRES: row non-empty, of length dims once set, and no
  /// keypoints (use the keypoint overload for all rows or none); checked.
  void AppendRow(const std::vector<float>& row) {
    PB_CHECK(keypoints.empty()) << "descriptor with keypoints: append rows with their keypoint";
    AppendValues(row);
  }
  void AppendRow(const std::vector<float>& row, const Keypoint& keypoint) {
    PB_CHECK(keypoints.size() == rows()) << "descriptor without keypoints: append rows without one";
    AppendValues(row);
    keypoints.push_back(keypoint);
  }

  /// A one-row descriptor (REQUIRES: non-empty, checked).
  static Descriptor Single(std::vector<float> row) {
    PB_CHECK(!row.empty()) << "empty descriptor row";
    Descriptor d;
    d.dims = row.size();
    d.values = std::move(row);
    return d;
  }
  /// Rows of equal, non-zero length (checked); no rows gives an empty descriptor.
  static Descriptor FromRows(const std::vector<std::vector<float>>& rows) {
    Descriptor d;
    if (!rows.empty()) d.values.reserve(rows.size() * rows.front().size());
    for (const auto& r : rows) d.AppendValues(r);
    return d;
  }

 private:
  void AppendValues(const std::vector<float>& row) {
    PB_CHECK(!row.empty()) << "empty descriptor row";
    if (dims == 0) dims = row.size();
    PB_CHECK(row.size() == dims) << "descriptor row of " << row.size() << " values, expected " << dims;
    values.insert(values.end(), row.begin(), row.end());
  }
};

using DescriptorPtr = std::shared_ptr<const Descriptor>;

/// Approximate heap footprint of a descriptor, bytes (the extraction cache's memory bound).
inline size_t ApproxBytes(const Descriptor& d) {
  return sizeof(Descriptor) + d.values.capacity() * sizeof(float) + d.keypoints.capacity() * sizeof(Keypoint);
}

/// Computes one value per sample: a descriptor, or an intermediate that several descriptors share
/// (p15's voxelised view). Implementations are small immutable objects made from a method's params.
///
/// Contract (what makes caching safe): Extract's value and status are deterministic functions of the
/// sample's cloud and seed and of ParamsKey(); two extractors with equal Name() and ParamsKey() return
/// equal values for the same sample. Error messages may name the calling method (a cache returns the
/// first caller's message). Extract is const and may be called concurrently.
template <class T>
class Extractor {
 public:
  using Value = T;
  using ValuePtr = std::shared_ptr<const T>;
  virtual ~Extractor() = default;
  /// Stable snake_case name of what is extracted (e.g. "pcl_vfh", "p01_cvfh", "p15_voxelized_view").
  virtual std::string Name() const = 0;
  /// Canonical text of every setting the value depends on besides the sample (usually the params'
  /// JSON dump); never the method name used in messages.
  virtual std::string ParamsKey() const = 0;
  /// The value of `sample`. Errors (bad input: null or too small cloud) name the method and the
  /// sample. `times` (may be null) receives the stages the computation ran.
  virtual Result<ValuePtr> Extract(const Sample& sample, StageTimes* times) const = 0;
};

using DescriptorExtractor = Extractor<Descriptor>;

/// A computed value as the shared pointer Extract returns (errors passed through).
template <class T>
Result<std::shared_ptr<const T>> Share(Result<T> made) {
  if (!made.ok()) return made.status();
  return std::shared_ptr<const T>(std::make_shared<const T>(std::move(made).value()));
}

}  // namespace perceptbench
