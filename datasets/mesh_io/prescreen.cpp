#include "datasets/mesh_io/prescreen.h"

#include <cstring>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <utility>
#include <vector>

namespace perceptbench::mesh_io_internal {
namespace {

using nlohmann::json;

bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

std::vector<std::string_view> Split(std::string_view line) {
  std::vector<std::string_view> out;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && IsSpace(line[i])) ++i;
    const size_t start = i;
    while (i < line.size() && !IsSpace(line[i])) ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

// A file's token as it may appear in a one-line message: bytes outside printable ASCII as \xNN, at
// most 32 bytes of the token (then "...").
std::string Quoted(std::string_view token) {
  static const char* kHex = "0123456789abcdef";
  std::string out;
  for (size_t i = 0; i < token.size() && i < 32; ++i) {
    const auto c = static_cast<unsigned char>(token[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15];
    }
  }
  if (token.size() > 32) out += "...";
  return "'" + out + "'";
}

// Non-negative decimal integer that fits in 63 bits (no sign, no exponent).
bool ParseCount(std::string_view s, uint64_t* out) {
  if (s.empty() || s.size() > 18) return false;
  uint64_t v = 0;
  for (char c : s) {
    if (c < '0' || c > '9') return false;
    v = v * 10 + static_cast<uint64_t>(c - '0');
  }
  *out = v;
  return true;
}

// Optionally signed decimal integer with at most 18 digits.
bool ParseIndex(std::string_view s, int64_t* out) {
  bool neg = false;
  if (!s.empty() && (s[0] == '-' || s[0] == '+')) {
    neg = s[0] == '-';
    s.remove_prefix(1);
  }
  uint64_t v = 0;
  if (!ParseCount(s, &v)) return false;
  *out = neg ? -static_cast<int64_t>(v) : static_cast<int64_t>(v);
  return true;
}

uint32_t ReadU32(std::string_view b, size_t offset) {
  uint32_t v;
  std::memcpy(&v, b.data() + offset, 4);  // little-endian host (x86-64), as the formats store it
  return v;
}

// Calls fn(line_number, line) for every line (without the terminator).
template <typename Fn>
Status ForEachLine(std::string_view b, Fn fn) {
  size_t pos = 0;
  int64_t line_no = 0;
  while (pos < b.size()) {
    size_t eol = b.find('\n', pos);
    if (eol == std::string_view::npos) eol = b.size();
    ++line_no;
    PB_RETURN_IF_ERROR(fn(line_no, b.substr(pos, eol - pos)));
    pos = eol + 1;
  }
  return Status::Ok();
}

int PlyTypeSize(std::string_view t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "int32" || t == "uint32" || t == "float" || t == "float32") return 4;
  if (t == "double" || t == "float64") return 8;
  return 0;
}

// ---- glTF helpers: collections are arrays (glTF 2) or objects keyed by id (glTF 1).
struct Entry {
  std::string key;
  const json* value;
};
std::vector<Entry> Collection(const json& root, const char* name) {
  std::vector<Entry> out;
  auto it = root.find(name);
  if (it == root.end()) return out;
  if (it->is_array()) {
    for (size_t i = 0; i < it->size(); ++i) out.push_back({std::to_string(i), &(*it)[i]});
  } else if (it->is_object()) {
    for (auto e = it->begin(); e != it->end(); ++e) out.push_back({e.key(), &e.value()});
  }
  return out;
}
const Entry* Lookup(const std::vector<Entry>& coll, const json& ref) {
  std::string key;
  if (ref.is_number_unsigned()) {
    key = std::to_string(ref.get<uint64_t>());
  } else if (ref.is_number_integer() && ref.get<int64_t>() >= 0) {
    key = std::to_string(ref.get<int64_t>());
  } else if (ref.is_string()) {
    key = ref.get<std::string>();
  } else {
    return nullptr;
  }
  for (const auto& e : coll) {
    if (e.key == key) return &e;
  }
  return nullptr;
}
// Reads an optional non-negative integer member; `present` tells whether it was there.
Status GetCount(const json& obj, const char* member, const std::string& where, uint64_t* out, bool* present = nullptr) {
  if (present) *present = false;
  if (!obj.is_object()) return InvalidInput("glTF " + where + " is not an object");
  auto it = obj.find(member);
  if (it == obj.end()) return Status::Ok();
  if (it->is_number_unsigned()) {
    *out = it->get<uint64_t>();
  } else if (it->is_number_integer() && it->get<int64_t>() >= 0) {
    *out = static_cast<uint64_t>(it->get<int64_t>());
  } else {
    return InvalidInput("glTF " + where + "." + member + " is not a non-negative integer");
  }
  if (present) *present = true;
  return Status::Ok();
}

int ComponentBytes(uint64_t component_type) {
  switch (component_type) {
    case 5120: case 5121: return 1;  // (unsigned) byte
    case 5122: case 5123: return 2;  // (unsigned) short
    case 5125: case 5126: return 4;  // unsigned int, float
    default: return 0;
  }
}
int TypeComponents(const std::string& type) {
  if (type == "SCALAR") return 1;
  if (type == "VEC2") return 2;
  if (type == "VEC3") return 3;
  if (type == "VEC4" || type == "MAT2") return 4;
  if (type == "MAT3") return 9;
  if (type == "MAT4") return 16;
  return 0;
}

}  // namespace

Status PrescreenPly(std::string_view b) {
  if (b.substr(0, 3) != "ply") return InvalidInput("not a PLY file: it does not start with 'ply'");
  constexpr size_t kMaxHeader = 1 << 20;
  struct Element {
    std::string name;
    uint64_t count = 0;
    uint64_t fixed_bytes = 0;  // binary: bytes of scalar properties + list counts
    uint64_t properties = 0;
  };
  std::vector<Element> elements;
  enum class Format { kUnknown, kAscii, kBinary } format = Format::kUnknown;
  size_t pos = 0, header_end = std::string_view::npos;
  int line_no = 0;
  while (pos < b.size() && pos < kMaxHeader) {
    const size_t eol = b.find('\n', pos);
    if (eol == std::string_view::npos) break;
    const std::string_view line = b.substr(pos, eol - pos);
    pos = eol + 1;
    ++line_no;
    const auto tok = Split(line);
    if (tok.empty()) continue;
    const std::string at = "PLY header line " + std::to_string(line_no) + ": ";
    if (tok[0] == "end_header") {
      header_end = pos;
      break;
    } else if (tok[0] == "format") {
      if (tok.size() < 2) return InvalidInput(at + "format without a value");
      if (tok[1] == "ascii") {
        format = Format::kAscii;
      } else if (tok[1] == "binary_little_endian" || tok[1] == "binary_big_endian") {
        format = Format::kBinary;
      } else {
        return InvalidInput(at + "unknown format " + Quoted(tok[1]));
      }
    } else if (tok[0] == "element") {
      Element e;
      if (tok.size() < 3 || !ParseCount(tok[2], &e.count)) {
        return InvalidInput(at + "element count is not a non-negative integer");
      }
      e.name = std::string(tok[1]);
      elements.push_back(std::move(e));
    } else if (tok[0] == "property") {
      if (elements.empty()) return InvalidInput(at + "property before any element");
      Element& e = elements.back();
      if (tok.size() >= 2 && tok[1] == "list") {
        if (tok.size() < 5 || PlyTypeSize(tok[2]) == 0 || PlyTypeSize(tok[3]) == 0) {
          return InvalidInput(at + "malformed list property");
        }
        e.fixed_bytes += PlyTypeSize(tok[2]);
      } else {
        if (tok.size() < 3 || PlyTypeSize(tok[1]) == 0) return InvalidInput(at + "malformed property");
        e.fixed_bytes += PlyTypeSize(tok[1]);
      }
      ++e.properties;
    } else if (tok[0] != "comment" && tok[0] != "obj_info" && tok[0] != "ply") {
      return InvalidInput(at + "unknown keyword " + Quoted(tok[0]));
    }
  }
  if (header_end == std::string_view::npos) {
    return InvalidInput(std::string("PLY header has no end_header line") + (pos >= kMaxHeader ? " in its first 1 MiB" : ""));
  }
  if (format == Format::kUnknown) return InvalidInput("PLY header has no format line");
  const uint64_t body = b.size() - header_end;
  uint64_t total = 0;
  for (const auto& e : elements) {
    // Smallest encoding of one element: binary = its fixed bytes (empty lists); ASCII = one digit and one
    // separator per property. At least one byte, so a property-less element cannot claim a huge count.
    const uint64_t per = std::max<uint64_t>(1, format == Format::kAscii ? 2 * e.properties : e.fixed_bytes);
    if (e.count > body / per || total + e.count * per > body) {
      return InvalidInput("PLY declares " + std::to_string(e.count) + " '" + e.name + "' elements (at least " +
                          std::to_string(per) + " bytes each) but only " + std::to_string(body) +
                          " bytes follow the header");
    }
    total += e.count * per;
  }
  return Status::Ok();
}

Status PrescreenOff(std::string_view b) {
  // Header: [C][N][ST][4][n]OFF, optional dimension (nOFF), then vertex, face and edge counts; then one line
  // per vertex and one per face ("k i1 .. ik [colour]"). assimp clamps out-of-range face indices silently,
  // so they are checked here, as are the counts (against the file size first, before anything is counted).
  std::vector<std::string_view> header;
  size_t header_need = 0;  // tokens up to and including the face count
  uint64_t nv = 0, nf = 0, vertices_seen = 0, faces_seen = 0;
  bool counted = false;
  Status status = ForEachLine(b, [&](int64_t line_no, std::string_view line) {
    const size_t hash = line.find('#');
    const auto tok = Split(hash == std::string_view::npos ? line : line.substr(0, hash));
    if (tok.empty()) return Status::Ok();
    if (!counted) {
      for (auto t : tok) {
        header.push_back(t);
        if (header.size() == 1) {
          if (t.size() < 3 || t.substr(t.size() - 3) != "OFF") return InvalidInput("not an OFF file: no OFF keyword at the start");
          header_need = t == "nOFF" ? 4 : 3;
        }
        if (header.size() == header_need) break;
      }
      if (header.size() < header_need || header_need == 0) return Status::Ok();
      if (!ParseCount(header[header_need - 2], &nv) || !ParseCount(header[header_need - 1], &nf)) {
        return InvalidInput("OFF header: vertex and face counts are not non-negative integers");
      }
      // A vertex takes at least "x y z" plus a separator (6 bytes), a face "3 a b c" plus one (8 bytes).
      if (nv > b.size() / 6 || nf > b.size() / 8 || nv * 6 + nf * 8 > b.size() + 2) {
        return InvalidInput("OFF declares " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
                            " faces, more than " + std::to_string(b.size()) + " bytes can hold");
      }
      counted = true;
      return Status::Ok();
    }
    if (vertices_seen < nv) {
      ++vertices_seen;
      return Status::Ok();
    }
    if (faces_seen >= nf) return Status::Ok();
    ++faces_seen;
    const std::string at = "OFF line " + std::to_string(line_no) + ": ";
    uint64_t k = 0;
    if (!ParseCount(tok[0], &k)) return InvalidInput(at + "face vertex count is not a non-negative integer");
    if (k + 1 > tok.size()) return InvalidInput(at + "face lists fewer indices than its count " + std::to_string(k));
    for (uint64_t i = 1; i <= k; ++i) {
      uint64_t idx = 0;
      if (!ParseCount(tok[i], &idx) || idx >= nv) {
        return InvalidInput(at + "face index " + std::string(tok[i]) + " is not in [0, " + std::to_string(nv) + ")");
      }
    }
    return Status::Ok();
  });
  PB_RETURN_IF_ERROR(status);
  if (!counted) return InvalidInput(header.empty() ? "not an OFF file: no OFF keyword at the start" : "OFF header is incomplete");
  if (vertices_seen < nv || faces_seen < nf) {
    return InvalidInput("OFF declares " + std::to_string(nv) + " vertices and " + std::to_string(nf) + " faces but has " +
                        std::to_string(vertices_seen) + " and " + std::to_string(faces_seen));
  }
  return Status::Ok();
}

Status PrescreenStl(std::string_view b) {
  size_t first = 0;
  while (first < b.size() && IsSpace(b[first])) ++first;
  const bool says_solid = b.substr(first, 5) == "solid";
  if (b.size() >= 84) {
    const uint64_t n = ReadU32(b, 80);
    if (84 + 50 * n == b.size()) return Status::Ok();  // consistent binary STL (even if it starts with "solid")
    if (!says_solid) {
      return InvalidInput("binary STL declares " + std::to_string(n) + " facets (" + std::to_string(84 + 50 * n) +
                          " bytes) but has " + std::to_string(b.size()) + " bytes");
    }
    return Status::Ok();  // ASCII STL: no counts to check
  }
  if (!says_solid) return InvalidInput("binary STL is shorter than its 84-byte header");
  return Status::Ok();
}

Status PrescreenObj(std::string_view b) {
  uint64_t total[3] = {0, 0, 0};  // v, vt, vn
  auto kind_of = [](std::string_view t) { return t == "v" ? 0 : t == "vt" ? 1 : t == "vn" ? 2 : -1; };
  auto first_token = [](std::string_view line) {
    size_t i = 0;
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    size_t j = i;
    while (j < line.size() && !IsSpace(line[j])) ++j;
    return line.substr(i, j - i);
  };
  PB_RETURN_IF_ERROR(ForEachLine(b, [&](int64_t, std::string_view line) {
    const int k = kind_of(first_token(line));
    if (k >= 0) ++total[k];
    return Status::Ok();
  }));
  uint64_t seen[3] = {0, 0, 0};
  return ForEachLine(b, [&](int64_t line_no, std::string_view line) {
    const std::string_view key = first_token(line);
    const int k = kind_of(key);
    if (k >= 0) {
      ++seen[k];
      return Status::Ok();
    }
    if (key != "f" && key != "l" && key != "p") return Status::Ok();
    const auto tok = Split(line);
    for (size_t t = 1; t < tok.size(); ++t) {
      std::string_view rest = tok[t];
      for (int comp = 0; comp < 3 && !rest.empty(); ++comp) {
        const size_t slash = rest.find('/');
        const std::string_view c = rest.substr(0, slash);
        rest = slash == std::string_view::npos ? std::string_view() : rest.substr(slash + 1);
        if (c.empty()) continue;
        int64_t idx = 0;
        if (!ParseIndex(c, &idx)) continue;  // not a number: assimp reports it
        const char* names[3] = {"vertex", "texture coordinate", "normal"};
        const std::string at = "OBJ line " + std::to_string(line_no) + ": " + names[comp] + " index " +
                               std::string(c);
        if (idx == 0) return InvalidInput(at + " is 0 (OBJ indices start at 1)");
        if (idx > 0 && static_cast<uint64_t>(idx) > total[comp]) {
          return InvalidInput(at + " is beyond the " + std::to_string(total[comp]) + " defined");
        }
        if (idx < 0 && static_cast<uint64_t>(-idx) > seen[comp]) {
          return InvalidInput(at + " reaches before the first of the " + std::to_string(seen[comp]) + " defined so far");
        }
      }
    }
    return Status::Ok();
  });
}

Status PrescreenGltfJson(std::string_view text, int64_t bin_chunk_bytes, const std::string& dir,
                         int64_t max_buffer_bytes) {
  const json root = json::parse(text.begin(), text.end(), nullptr, /*allow_exceptions=*/false);
  if (root.is_discarded()) return InvalidInput("glTF JSON does not parse");
  if (!root.is_object()) return InvalidInput("glTF JSON is not an object");
  const auto buffers = Collection(root, "buffers");
  const auto views = Collection(root, "bufferViews");
  const auto accessors = Collection(root, "accessors");
  const uint64_t max_buffer = static_cast<uint64_t>(max_buffer_bytes);
  // Declared buffer lengths (UINT64_MAX when a glTF 1 buffer leaves it out).
  std::vector<uint64_t> buffer_len(buffers.size(), std::numeric_limits<uint64_t>::max());
  for (size_t i = 0; i < buffers.size(); ++i) {
    const json& buf = *buffers[i].value;
    const std::string where = "buffers[" + buffers[i].key + "]";
    bool present = false;
    uint64_t len = 0;
    PB_RETURN_IF_ERROR(GetCount(buf, "byteLength", where, &len, &present));
    if (!present) continue;
    if (len > max_buffer) return InvalidInput("glTF " + where + " declares " + std::to_string(len) + " bytes, over the cap");
    buffer_len[i] = len;
    auto uri = buf.find("uri");
    const bool glb_chunk = uri == buf.end() || buffers[i].key == "binary_glTF";
    if (glb_chunk) {
      if (bin_chunk_bytes < 0) return InvalidInput("glTF " + where + " has no uri and there is no GLB binary chunk");
      if (len > static_cast<uint64_t>(bin_chunk_bytes)) {
        return InvalidInput("glTF " + where + " declares " + std::to_string(len) + " bytes but the GLB binary chunk has " +
                            std::to_string(bin_chunk_bytes));
      }
    } else if (uri->is_string()) {
      const std::string u = uri->get<std::string>();
      if (u.rfind("data:", 0) == 0) {
        const size_t comma = u.find(',');
        const uint64_t payload = comma == std::string::npos ? 0 : u.size() - comma - 1;
        if (len > payload / 4 * 3 + 3) {
          return InvalidInput("glTF " + where + " declares " + std::to_string(len) + " bytes but its data URI holds fewer");
        }
      } else {
        std::error_code ec;
        const auto size = std::filesystem::file_size(std::filesystem::path(dir) / u, ec);
        if (!ec && size < len) {
          return InvalidInput("glTF " + where + " declares " + std::to_string(len) + " bytes but '" + u + "' has " +
                              std::to_string(size));
        }
      }
    } else {
      return InvalidInput("glTF " + where + ".uri is not a string");
    }
  }
  std::vector<uint64_t> view_len(views.size(), 0), view_stride(views.size(), 0);
  for (size_t i = 0; i < views.size(); ++i) {
    const json& v = *views[i].value;
    const std::string where = "bufferViews[" + views[i].key + "]";
    if (!v.is_object() || !v.contains("buffer")) return InvalidInput("glTF " + where + " has no buffer");
    const Entry* buf = Lookup(buffers, v["buffer"]);
    if (!buf) return InvalidInput("glTF " + where + ".buffer does not name a buffer");
    uint64_t offset = 0, len = 0, stride = 0;
    PB_RETURN_IF_ERROR(GetCount(v, "byteOffset", where, &offset));
    PB_RETURN_IF_ERROR(GetCount(v, "byteLength", where, &len));
    PB_RETURN_IF_ERROR(GetCount(v, "byteStride", where, &stride));
    const uint64_t blen = buffer_len[buf - buffers.data()];
    if (offset > max_buffer || len > max_buffer || (blen != std::numeric_limits<uint64_t>::max() && offset + len > blen)) {
      return InvalidInput("glTF " + where + " (offset " + std::to_string(offset) + ", length " + std::to_string(len) +
                          ") runs past its buffer");
    }
    if (stride > 255) return InvalidInput("glTF " + where + ".byteStride " + std::to_string(stride) + " is over 255");
    view_len[i] = len;
    view_stride[i] = stride;
  }
  for (const auto& a : accessors) {
    const json& acc = *a.value;
    const std::string where = "accessors[" + a.key + "]";
    uint64_t count = 0, offset = 0, ctype = 0;
    PB_RETURN_IF_ERROR(GetCount(acc, "count", where, &count));
    PB_RETURN_IF_ERROR(GetCount(acc, "byteOffset", where, &offset));
    PB_RETURN_IF_ERROR(GetCount(acc, "componentType", where, &ctype));
    auto type = acc.find("type");
    const int comps = type != acc.end() && type->is_string() ? TypeComponents(type->get<std::string>()) : 0;
    if (ComponentBytes(ctype) == 0 || comps == 0) {
      return InvalidInput("glTF " + where + " has an unknown componentType or type");
    }
    const uint64_t elem = static_cast<uint64_t>(ComponentBytes(ctype)) * comps;
    if (count > max_buffer / elem) {
      return InvalidInput("glTF " + where + " declares " + std::to_string(count) + " elements, over the buffer cap");
    }
    auto view_ref = acc.find("bufferView");
    if (view_ref != acc.end() && count > 0) {
      const Entry* view = Lookup(views, *view_ref);
      if (!view) return InvalidInput("glTF " + where + ".bufferView does not name a buffer view");
      const size_t vi = view - views.data();
      const uint64_t stride = view_stride[vi] ? view_stride[vi] : elem;
      if (offset > view_len[vi] || (count - 1) > (view_len[vi] - offset) / stride ||
          offset + stride * (count - 1) + elem > view_len[vi]) {
        return InvalidInput("glTF " + where + " (" + std::to_string(count) + " elements of " + std::to_string(elem) +
                            " bytes) runs past its buffer view of " + std::to_string(view_len[vi]) + " bytes");
      }
    }
    auto sparse = acc.find("sparse");
    if (sparse != acc.end()) {
      uint64_t sparse_count = 0;
      PB_RETURN_IF_ERROR(GetCount(*sparse, "count", where + ".sparse", &sparse_count));
      if (sparse_count > count) return InvalidInput("glTF " + where + ".sparse.count exceeds count");
    }
  }
  return Status::Ok();
}

Status PrescreenGlb(std::string_view b, const std::string& dir, int64_t max_buffer_bytes) {
  if (b.size() < 12) return InvalidInput("GLB is shorter than its 12-byte header");
  if (ReadU32(b, 0) != 0x46546C67u) return InvalidInput("not a GLB file: bad magic");
  const uint32_t version = ReadU32(b, 4);
  const uint64_t length = ReadU32(b, 8);
  if (length > b.size()) {
    return InvalidInput("GLB header declares " + std::to_string(length) + " bytes but the file has " +
                        std::to_string(b.size()));
  }
  if (version == 2) {
    uint64_t off = 12;
    std::string_view json_chunk;
    int64_t bin = -1;
    bool first = true;
    while (off + 8 <= length) {
      const uint64_t clen = ReadU32(b, off), ctype = ReadU32(b, off + 4);
      if (clen > length - off - 8) {
        return InvalidInput("GLB chunk at byte " + std::to_string(off) + " declares " + std::to_string(clen) +
                            " bytes, past the end");
      }
      if (first && ctype != 0x4E4F534Au) return InvalidInput("GLB's first chunk is not JSON");
      if (first) json_chunk = b.substr(off + 8, clen);
      if (!first && ctype == 0x004E4942u && bin < 0) bin = static_cast<int64_t>(clen);
      first = false;
      off += 8 + clen;
    }
    if (first) return InvalidInput("GLB has no JSON chunk");
    return PrescreenGltfJson(json_chunk, bin, dir, max_buffer_bytes);
  }
  if (version == 1) {
    if (length < 20) return InvalidInput("GLB v1 is shorter than its 20-byte header");
    const uint64_t content = ReadU32(b, 12);
    if (content > length - 20) return InvalidInput("GLB v1 content length runs past the end");
    return PrescreenGltfJson(b.substr(20, content), static_cast<int64_t>(length - 20 - content), dir, max_buffer_bytes);
  }
  return InvalidInput("unsupported GLB version " + std::to_string(version));
}

Status PrescreenMeshBytes(std::string_view bytes, const std::string& ext, const std::string& dir,
                          int64_t max_buffer_bytes) {
  if (ext == "ply") return PrescreenPly(bytes);
  if (ext == "off") return PrescreenOff(bytes);
  if (ext == "stl") return PrescreenStl(bytes);
  if (ext == "obj") return PrescreenObj(bytes);
  if (ext == "gltf") return PrescreenGltfJson(bytes, -1, dir, max_buffer_bytes);
  if (ext == "glb") return PrescreenGlb(bytes, dir, max_buffer_bytes);
  return InvalidInput("no pre-screen for extension '" + ext + "'");
}

}  // namespace perceptbench::mesh_io_internal
