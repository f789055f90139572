#include "datasets/clouds/cloud_header_scan.h"

#include <charconv>
#include <cstring>

namespace perceptbench::cloud_scan {
namespace {

// Header budgets: far above any real file, small enough that a hostile header cannot make us
// allocate or loop much.
constexpr size_t kMaxHeaderBytes = 64 * 1024;
constexpr size_t kMaxFields = 1024;
constexpr int kMaxFieldCount = 100000;         // elements of one field (VFH has 308)
constexpr uint64_t kMaxPointStep = 1u << 20;   // bytes per point
constexpr uint64_t kMaxPoints = uint64_t{1} << 31;
// LZF emits at most 264 bytes per 3-byte back reference, so a valid stream expands < 100x.
constexpr uint64_t kMaxLzfRatio = 100;
constexpr size_t kMaxPlyElements = 64;
constexpr size_t kMaxPlyProperties = 256;

std::vector<std::string_view> Tokens(std::string_view line) {
  std::vector<std::string_view> out;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
    if (j > i) out.push_back(line.substr(i, j - i));
    i = j;
  }
  return out;
}

bool ParseU64(std::string_view s, uint64_t* out) {
  if (s.empty()) return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), *out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

bool ParseInt(std::string_view s, int* out) {
  if (s.empty()) return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), *out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

std::string Str(std::string_view s) { return std::string(s); }

// Reads the next '\n'-terminated line starting at *pos (without the '\n'); false at end of input.
bool NextLine(std::string_view bytes, size_t* pos, std::string_view* line) {
  if (*pos >= bytes.size()) return false;
  const size_t nl = bytes.find('\n', *pos);
  if (nl == std::string_view::npos) {
    *line = bytes.substr(*pos);
    *pos = bytes.size();
  } else {
    *line = bytes.substr(*pos, nl - *pos);
    *pos = nl + 1;
  }
  return true;
}

uint32_t ReadU32Le(const char* p) {
  uint32_t v;
  std::memcpy(&v, p, 4);  // PCD stores these in host order; we only run on little-endian hosts
  return v;
}

}  // namespace

Result<PcdHeader> ScanPcd(std::string_view bytes, size_t max_data_bytes) {
  if (bytes.empty()) return InvalidInput("file is empty");
  PcdHeader h;
  bool have_fields = false, have_size = false, have_type = false, have_width = false,
       have_height = false, have_points = false, have_data = false;
  size_t pos = 0;
  std::string_view line;
  int line_no = 0;
  while (!have_data && NextLine(bytes, &pos, &line)) {
    ++line_no;
    if (pos > kMaxHeaderBytes) return InvalidInput("PCD header longer than 64 KiB (no DATA line?)");
    const auto tok = Tokens(line);
    if (tok.empty()) continue;
    const std::string_view key = tok[0];
    const std::string where = "header line " + std::to_string(line_no) + " (" + Str(key) + ")";
    if (key[0] == '#') continue;
    if (key == "VERSION") continue;
    const size_t n = tok.size() - 1;
    if (key == "FIELDS" || key == "COLUMNS") {
      if (have_fields) return InvalidInput(where + ": FIELDS given twice");
      if (n == 0) return InvalidInput(where + ": no field names");
      if (n > kMaxFields) return InvalidInput(where + ": more than 1024 fields");
      h.fields.resize(n);
      for (size_t i = 0; i < n; ++i) h.fields[i].name = Str(tok[i + 1]);
      have_fields = true;
    } else if (key == "SIZE") {
      if (!have_fields) return InvalidInput(where + ": SIZE before FIELDS");
      if (n != h.fields.size()) {
        return InvalidInput(where + ": " + std::to_string(n) + " sizes for " + std::to_string(h.fields.size()) +
                            " fields");
      }
      for (size_t i = 0; i < n; ++i) {
        int s = 0;
        if (!ParseInt(tok[i + 1], &s) || (s != 1 && s != 2 && s != 4 && s != 8)) {
          return InvalidInput(where + ": size '" + Str(tok[i + 1]) + "' of field '" + h.fields[i].name +
                              "' is not 1, 2, 4 or 8");
        }
        h.fields[i].size = s;
      }
      have_size = true;
    } else if (key == "TYPE") {
      if (!have_size) return InvalidInput(where + ": TYPE before SIZE");
      if (n != h.fields.size()) {
        return InvalidInput(where + ": " + std::to_string(n) + " types for " + std::to_string(h.fields.size()) +
                            " fields");
      }
      for (size_t i = 0; i < n; ++i) {
        const std::string_view t = tok[i + 1];
        if (t.size() != 1 || (t[0] != 'F' && t[0] != 'I' && t[0] != 'U')) {
          return InvalidInput(where + ": type '" + Str(t) + "' of field '" + h.fields[i].name +
                              "' is not F, I or U");
        }
        if (t[0] == 'F' && h.fields[i].size != 4 && h.fields[i].size != 8) {
          return InvalidInput(where + ": float field '" + h.fields[i].name + "' has size " +
                              std::to_string(h.fields[i].size));
        }
        h.fields[i].type = t[0];
      }
      have_type = true;
    } else if (key == "COUNT") {
      if (!have_type) return InvalidInput(where + ": COUNT before SIZE and TYPE");
      if (n != h.fields.size()) {
        return InvalidInput(where + ": " + std::to_string(n) + " counts for " + std::to_string(h.fields.size()) +
                            " fields");
      }
      for (size_t i = 0; i < n; ++i) {
        int c = 0;
        if (!ParseInt(tok[i + 1], &c) || c < 1 || c > kMaxFieldCount) {
          return InvalidInput(where + ": count '" + Str(tok[i + 1]) + "' of field '" + h.fields[i].name +
                              "' is not in [1, 100000]");
        }
        h.fields[i].count = c;
      }
    } else if (key == "WIDTH" || key == "HEIGHT" || key == "POINTS") {
      uint64_t v = 0;
      if (n != 1 || !ParseU64(tok[1], &v) || v > kMaxPoints) {
        return InvalidInput(where + ": expected one integer in [0, 2^31]");
      }
      if (key == "WIDTH") h.width = v, have_width = true;
      if (key == "HEIGHT") h.height = v, have_height = true;
      if (key == "POINTS") h.points = v, have_points = true;
    } else if (key == "VIEWPOINT") {
      if (n != 7) return InvalidInput(where + ": expected 7 numbers (tx ty tz qw qx qy qz)");
    } else if (key == "DATA") {
      if (n != 1) return InvalidInput(where + ": expected ascii, binary or binary_compressed");
      if (tok[1] == "ascii") {
        h.data = PcdData::kAscii;
      } else if (tok[1] == "binary") {
        h.data = PcdData::kBinary;
      } else if (tok[1] == "binary_compressed") {
        h.data = PcdData::kBinaryCompressed;
      } else {
        return InvalidInput(where + ": unknown data encoding '" + Str(tok[1]) + "'");
      }
      h.data_offset = pos;
      have_data = true;
    } else {
      return InvalidInput(where + ": unknown header keyword (not a PCD file?)");
    }
  }
  if (!have_data) return InvalidInput("PCD header has no DATA line (truncated or not a PCD file)");
  if (!have_fields || !have_size || !have_type) return InvalidInput("PCD header lacks FIELDS, SIZE or TYPE");
  if (!have_points && !have_width) return InvalidInput("PCD header lacks POINTS and WIDTH");
  // PCL's defaults: no HEIGHT = 1 row; no WIDTH = POINTS; no POINTS = WIDTH * HEIGHT (old files).
  if (!have_height) h.height = 1;
  if (!have_width) h.width = h.points;
  if (!have_points) h.points = h.width * h.height;
  if (h.height == 0 && h.points > 0) return InvalidInput("HEIGHT is 0");
  if (h.width * h.height != h.points) {
    return InvalidInput("WIDTH (" + std::to_string(h.width) + ") x HEIGHT (" + std::to_string(h.height) +
                        ") != POINTS (" + std::to_string(h.points) + ")");
  }
  for (const auto& f : h.fields) {
    h.point_step += uint64_t(f.size) * uint64_t(f.count);
    h.values_per_point += uint64_t(f.count);
  }
  if (h.point_step > kMaxPointStep) return InvalidInput("point size above 1 MiB");
  const uint64_t data_bytes = h.points * h.point_step;
  if (data_bytes > max_data_bytes) {
    return InvalidInput("header declares " + std::to_string(data_bytes) + " bytes of point data, above the " +
                        std::to_string(max_data_bytes) + "-byte limit");
  }
  const uint64_t body = bytes.size() - h.data_offset;
  if (h.points == 0) return h;
  switch (h.data) {
    case PcdData::kBinary:
      if (body < data_bytes) {
        return InvalidInput("truncated binary body: " + std::to_string(body) + " bytes, header needs " +
                            std::to_string(data_bytes));
      }
      break;
    case PcdData::kBinaryCompressed:
      if (body < 8) return InvalidInput("truncated binary_compressed body: no size words");
      h.compressed_size = ReadU32Le(bytes.data() + h.data_offset);
      h.uncompressed_size = ReadU32Le(bytes.data() + h.data_offset + 4);
      if (h.uncompressed_size != data_bytes) {
        return InvalidInput("binary_compressed uncompressed size " + std::to_string(h.uncompressed_size) +
                            " != POINTS x point size " + std::to_string(data_bytes));
      }
      if (body - 8 < h.compressed_size) {
        return InvalidInput("truncated binary_compressed body: " + std::to_string(body - 8) +
                            " bytes, header needs " + std::to_string(h.compressed_size));
      }
      if (h.compressed_size * kMaxLzfRatio + 1024 < data_bytes) {
        return InvalidInput("binary_compressed size " + std::to_string(h.compressed_size) +
                            " cannot expand to " + std::to_string(data_bytes) + " bytes");
      }
      break;
    case PcdData::kAscii:
      // Each value needs at least one character and one separator.
      if (h.points * h.values_per_point * 2 > body + 1) {
        return InvalidInput("truncated ascii body: " + std::to_string(body) + " bytes cannot hold " +
                            std::to_string(h.points) + " points of " + std::to_string(h.values_per_point) +
                            " values");
      }
      break;
  }
  return h;
}

int PlyTypeSize(std::string_view t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "int32" || t == "uint32" || t == "float" || t == "float32") return 4;
  if (t == "double" || t == "float64") return 8;
  return 0;
}

Result<PlyHeader> ScanPly(std::string_view bytes, size_t max_data_bytes) {
  if (bytes.empty()) return InvalidInput("file is empty");
  PlyHeader h;
  size_t pos = 0;
  std::string_view line;
  int line_no = 0;
  bool have_format = false, have_end = false;
  while (!have_end && NextLine(bytes, &pos, &line)) {
    ++line_no;
    if (pos > kMaxHeaderBytes) return InvalidInput("PLY header longer than 64 KiB (no end_header?)");
    const auto tok = Tokens(line);
    const std::string where = "PLY header line " + std::to_string(line_no);
    if (line_no == 1) {
      if (tok.size() != 1 || tok[0] != "ply") return InvalidInput("not a PLY file (first line is not 'ply')");
      continue;
    }
    if (tok.empty()) continue;
    const std::string_view key = tok[0];
    if (key == "comment") continue;
    if (key == "obj_info") {
      uint64_t v = 0;
      if (tok.size() == 3 && (tok[1] == "num_cols" || tok[1] == "num_rows") && ParseU64(tok[2], &v) && v <= kMaxPoints) {
        (tok[1] == "num_cols" ? h.obj_info_cols : h.obj_info_rows) = v;
      }
      continue;
    }
    if (key == "format") {
      if (tok.size() != 3 || tok[2] != "1.0") return InvalidInput(where + ": expected 'format <type> 1.0'");
      if (tok[1] == "ascii") {
        h.format = PlyFormat::kAscii;
      } else if (tok[1] == "binary_little_endian") {
        h.format = PlyFormat::kBinaryLittleEndian;
      } else if (tok[1] == "binary_big_endian") {
        h.format = PlyFormat::kBinaryBigEndian;
      } else {
        return InvalidInput(where + ": unknown format '" + Str(tok[1]) + "'");
      }
      have_format = true;
    } else if (key == "element") {
      uint64_t count = 0;
      if (tok.size() != 3 || !ParseU64(tok[2], &count) || count > kMaxPoints) {
        return InvalidInput(where + ": expected 'element <name> <count>' with count in [0, 2^31]");
      }
      if (h.elements.size() >= kMaxPlyElements) return InvalidInput(where + ": more than 64 elements");
      h.elements.push_back({Str(tok[1]), count, {}});
    } else if (key == "property") {
      if (h.elements.empty()) return InvalidInput(where + ": property before any element");
      auto& props = h.elements.back().properties;
      if (props.size() >= kMaxPlyProperties) return InvalidInput(where + ": more than 256 properties");
      PlyProperty p;
      if (tok.size() == 5 && tok[1] == "list") {
        p.is_list = true;
        p.count_type = Str(tok[2]);
        p.type = Str(tok[3]);
        p.name = Str(tok[4]);
        if (PlyTypeSize(p.count_type) == 0 || PlyTypeSize(p.type) == 0) {
          return InvalidInput(where + ": unknown list types '" + p.count_type + "'/'" + p.type + "'");
        }
        if (p.count_type == "float" || p.count_type == "float32" || p.count_type == "double" ||
            p.count_type == "float64") {
          return InvalidInput(where + ": list count type must be an integer");
        }
      } else if (tok.size() == 3) {
        p.type = Str(tok[1]);
        p.name = Str(tok[2]);
        if (PlyTypeSize(p.type) == 0) return InvalidInput(where + ": unknown property type '" + p.type + "'");
      } else {
        return InvalidInput(where + ": malformed property line");
      }
      props.push_back(std::move(p));
    } else if (key == "end_header") {
      have_end = true;
    } else {
      return InvalidInput(where + ": unknown header keyword '" + Str(key) + "'");
    }
  }
  if (!have_end) return InvalidInput("PLY header has no end_header (truncated?)");
  if (!have_format) return InvalidInput("PLY header has no format line");
  h.body_offset = pos;
  const PlyElement* vertex = nullptr;
  for (size_t i = 0; i < h.elements.size(); ++i) {
    if (h.elements[i].name != "vertex") continue;
    if (vertex != nullptr) return InvalidInput("PLY has two 'vertex' elements");
    vertex = &h.elements[i];
    h.vertex_element = i;
  }
  if (vertex == nullptr) return InvalidInput("PLY has no 'vertex' element");
  for (size_t i = 0; i < vertex->properties.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      if (vertex->properties[i].name == vertex->properties[j].name) {
        return InvalidInput("PLY vertex property '" + vertex->properties[i].name + "' is declared twice");
      }
    }
  }
  for (const char* axis : {"x", "y", "z"}) {
    bool found = false;
    for (const auto& p : vertex->properties) found = found || (p.name == axis && !p.is_list);
    if (!found) return InvalidInput(std::string("PLY vertex element has no scalar property '") + axis + "'");
  }
  h.vertex_count = vertex->count;
  uint64_t vertex_bytes = 0;
  for (const auto& p : vertex->properties) vertex_bytes += p.is_list ? 0 : PlyTypeSize(p.type);
  if (vertex_bytes * h.vertex_count > max_data_bytes) {
    return InvalidInput("PLY declares " + std::to_string(h.vertex_count) + " vertices, above the data limit");
  }
  const uint64_t body = bytes.size() - h.body_offset;
  uint64_t min_body = 0;
  for (const auto& e : h.elements) {
    uint64_t per_entry = 0;
    for (const auto& p : e.properties) {
      if (h.format == PlyFormat::kAscii) {
        per_entry += 2;  // at least one character and one separator
      } else {
        per_entry += PlyTypeSize(p.is_list ? p.count_type : p.type);
      }
    }
    min_body += per_entry * e.count;
  }
  if (h.format == PlyFormat::kAscii ? min_body > body + 1 : min_body > body) {
    return InvalidInput("truncated PLY body: " + std::to_string(body) + " bytes, header needs at least " +
                        std::to_string(min_body));
  }
  return h;
}

}  // namespace perceptbench::cloud_scan
