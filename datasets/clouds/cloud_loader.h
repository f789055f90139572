// Point-cloud files (PCD, PLY) in and out, hardened against malformed input.
//
// PCL's readers may return -1, throw, or crash (SIGSEGV/SIGBUS) on malformed or truncated files
// (reference/reliability.md 1.2: PCL #2122, #2138, #4958, #5854, CVE-2024-53432). LoadCloud therefore
// reads the file into memory, validates the header itself (field sizes and counts, WIDTH x HEIGHT =
// POINTS, body length against the header, allocation bounds) and only then hands the bytes to PCL
// (PCDReader::readHeader / readBodyBinary / readBodyASCII on the in-memory buffer, never mmap).
// PLY is parsed by our own bounds-checked reader after the same kind of header validation: PCL 1.13's
// PLYReader aborts on an assert for some valid-looking headers (found by the cloud fuzzer) and trusts
// obj_info sizes. A malformed file is a Status naming the file, never a crash.
//
// PCL types are only forward-declared here; include <pcl/point_cloud.h> and <pcl/point_types.h>
// where the points are used.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "datasets/core/status.h"

namespace pcl {
struct PointXYZ;
struct PointXYZRGB;
struct PointXYZRGBA;
struct PointXYZRGBL;
struct PointNormal;
struct PointXYZRGBNormal;
template <typename PointT>
class PointCloud;
}  // namespace pcl

namespace perceptbench {

/// Which of the fields the loader understands were present in the file.
struct CloudFields {
  bool xyz = false;     // x, y, z (always true for a loaded cloud)
  bool rgb = false;     // "rgb" or "rgba" (packed) or PLY red/green/blue
  bool alpha = false;   // alpha came from the file ("rgba" field / PLY alpha); else set to 255
  bool label = false;   // "label" (uint32 in the cloud; e.g. the OSD ground-truth labels)
  bool normals = false; // normal_x/y/z present in the file (not kept in PointXYZRGBL)
  std::vector<std::string> names;  // every field name in file order, e.g. {"label","x","y","z","rgba"}
};

/// File encodings LoadCloud recognises.
enum class CloudEncoding { kPcdAscii, kPcdBinary, kPcdBinaryCompressed, kPlyAscii, kPlyBinary };
const char* CloudEncodingName(CloudEncoding e);  // "pcd_ascii", "pcd_binary", ...

/// A cloud as loaded from a file. Copies share `cloud` (shared_ptr): clone before mutating a shared one.
struct LoadedCloud {
  std::string path;
  /// The points, layout exactly as in the file (organized: width x height, row-major, NaN kept).
  /// Coordinates in the file's frame and units (PCL test data and OSD: metres, camera frame).
  std::shared_ptr<pcl::PointCloud<pcl::PointXYZRGBL>> cloud;
  CloudFields fields;
  CloudEncoding encoding = CloudEncoding::kPcdBinary;
  uint32_t width = 0;
  uint32_t height = 0;
  bool organized = false;      // height > 1
  size_t num_points = 0;       // width * height
  size_t finite_points = 0;    // points whose x, y, z are all finite
  bool is_dense = false;       // recomputed: finite_points == num_points (the header's flag is ignored)
};

struct CloudLoadOptions {
  /// Upper bound on the decoded point data (bytes); larger files are rejected before allocating.
  size_t max_data_bytes = size_t{2} << 30;  // 2 GiB; a 640x480 XYZRGBL cloud is ~10 MB
};

/// Loads a PCD (ascii, binary, binary_compressed) or PLY (ascii, binary little/big endian) file.
/// The format comes from the extension (.pcd/.ply, any case), else from the leading bytes.
/// Requires x, y, z fields; rgb/rgba/label are optional. Errors name the file.
Result<LoadedCloud> LoadCloud(const std::string& path, const CloudLoadOptions& options = {});
/// Same for PCD bytes already in memory; `name` is used in messages (e.g. the file name). Used by the
/// fuzzer; never touches the file system.
Result<LoadedCloud> LoadPcdFromMemory(std::string_view bytes, const std::string& name,
                                      const CloudLoadOptions& options = {});

enum class PcdEncoding { kAscii, kBinary, kBinaryCompressed };

/// Writes `cloud` as PCD atomically: PCL writes a temp file in the same directory, which is fsynced
/// and renamed over `path` (parent directories are created). Organisation (width/height) and
/// is_dense are written as they are in `cloud`. Rejects an empty cloud (PCL cannot write one).
/// Instantiated for PointXYZ, PointXYZRGB, PointXYZRGBA, PointXYZRGBL, PointNormal, PointXYZRGBNormal.
template <typename PointT>
Status SavePcd(const pcl::PointCloud<PointT>& cloud, const std::string& path,
               PcdEncoding encoding = PcdEncoding::kBinaryCompressed);

}  // namespace perceptbench
