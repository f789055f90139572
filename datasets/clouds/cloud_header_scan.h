// Strict pre-scan of PCD and PLY headers (no PCL): everything LoadCloud checks before it lets PCL
// touch the bytes. Each check answers one known PCL crash (reference/reliability.md 1.2):
// allocation from an untrusted POINTS/element count, a body shorter than the header promises
// (SIGBUS in the mmap'd reader, #4958), compressed sizes that disagree with the header (#2261),
// field/size/type/count lists of different lengths (#2138), empty files (#5854).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "datasets/core/status.h"

namespace perceptbench::cloud_scan {

struct PcdField {
  std::string name;
  int size = 4;     // bytes per element: 1, 2, 4 or 8
  char type = 'F';  // 'F' float, 'I' signed, 'U' unsigned
  int count = 1;    // elements per point
};

enum class PcdData { kAscii, kBinary, kBinaryCompressed };

struct PcdHeader {
  std::vector<PcdField> fields;
  uint64_t width = 0;
  uint64_t height = 0;
  uint64_t points = 0;
  PcdData data = PcdData::kAscii;
  size_t data_offset = 0;       // first byte after the DATA line
  uint64_t point_step = 0;      // bytes per point (sum of size * count)
  uint64_t values_per_point = 0;  // sum of counts
  // binary_compressed only: the two uint32 words at data_offset.
  uint64_t compressed_size = 0;
  uint64_t uncompressed_size = 0;
};

/// Parses and validates a PCD header and checks the body length against it. `max_data_bytes`
/// bounds points * point_step. Messages do not include the file name (the caller adds it).
Result<PcdHeader> ScanPcd(std::string_view bytes, size_t max_data_bytes);

struct PlyProperty {
  std::string name;
  std::string type;        // scalar type, or the item type of a list
  std::string count_type;  // list only: type of the leading count
  bool is_list = false;
};

struct PlyElement {
  std::string name;
  uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

enum class PlyFormat { kAscii, kBinaryLittleEndian, kBinaryBigEndian };

struct PlyHeader {
  PlyFormat format = PlyFormat::kAscii;
  std::vector<PlyElement> elements;
  size_t body_offset = 0;  // first byte after "end_header\n"
  uint64_t vertex_count = 0;
  size_t vertex_element = 0;  // index of the "vertex" element in `elements`
  // PCL's organized-cloud convention: "obj_info num_cols W" / "obj_info num_rows H" (0 = absent).
  uint64_t obj_info_cols = 0;
  uint64_t obj_info_rows = 0;
};

/// Parses and validates a PLY header (requires a "vertex" element with scalar x, y, z) and checks
/// that the body can hold what the header declares (minimum size for binary, a lower bound on the
/// number of bytes per entry for ascii). `max_data_bytes` bounds vertex_count * bytes per vertex.
Result<PlyHeader> ScanPly(std::string_view bytes, size_t max_data_bytes);

/// Size in bytes of a PLY scalar type name ("uchar", "float32", ...), or 0 if unknown.
int PlyTypeSize(std::string_view type);

}  // namespace perceptbench::cloud_scan
