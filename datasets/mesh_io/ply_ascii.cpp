#include "datasets/mesh_io/ply_ascii.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <vector>

namespace perceptbench::mesh_io_internal {
namespace {

constexpr std::string_view kEndHeader = "end_header\n";

enum class Scalar { kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kFloat32, kFloat64, kInvalid };

Scalar ParseScalar(std::string_view name) {
  if (name == "char" || name == "int8") return Scalar::kInt8;
  if (name == "uchar" || name == "uint8") return Scalar::kUint8;
  if (name == "short" || name == "int16") return Scalar::kInt16;
  if (name == "ushort" || name == "uint16") return Scalar::kUint16;
  if (name == "int" || name == "int32") return Scalar::kInt32;
  if (name == "uint" || name == "uint32") return Scalar::kUint32;
  if (name == "float" || name == "float32") return Scalar::kFloat32;
  if (name == "double" || name == "float64") return Scalar::kFloat64;
  return Scalar::kInvalid;
}

size_t ScalarBytes(Scalar s) {
  switch (s) {
    case Scalar::kInt8: case Scalar::kUint8: return 1;
    case Scalar::kInt16: case Scalar::kUint16: return 2;
    case Scalar::kInt32: case Scalar::kUint32: case Scalar::kFloat32: return 4;
    case Scalar::kFloat64: return 8;
    case Scalar::kInvalid: break;
  }
  return 0;
}

struct Property {
  bool is_list = false;
  Scalar count_type = Scalar::kInvalid;  // lists only
  Scalar value_type = Scalar::kInvalid;
};

struct Element {
  uint64_t count = 0;
  std::vector<Property> properties;
};

std::vector<std::string_view> Words(std::string_view line) {
  std::vector<std::string_view> out;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

// Reads binary values in the file's byte order and prints them as ASCII PLY tokens.
class BodyReader {
 public:
  BodyReader(std::string_view body, bool big_endian) : body_(body), big_endian_(big_endian) {}

  // Appends the value's text to `out`; false when the body ends before the value.
  bool Print(Scalar type, std::string* out, uint64_t* as_count = nullptr) {
    const size_t n = ScalarBytes(type);
    if (pos_ + n > body_.size()) return false;
    std::array<unsigned char, 8> raw{};
    std::memcpy(raw.data(), body_.data() + pos_, n);
    pos_ += n;
    if (big_endian_) std::reverse(raw.begin(), raw.begin() + n);  // this machine is little-endian
    char text[32];
    std::to_chars_result r{};
    switch (type) {
      case Scalar::kInt8: r = Int<int8_t>(raw, text, as_count); break;
      case Scalar::kUint8: r = Int<uint8_t>(raw, text, as_count); break;
      case Scalar::kInt16: r = Int<int16_t>(raw, text, as_count); break;
      case Scalar::kUint16: r = Int<uint16_t>(raw, text, as_count); break;
      case Scalar::kInt32: r = Int<int32_t>(raw, text, as_count); break;
      case Scalar::kUint32: r = Int<uint32_t>(raw, text, as_count); break;
      case Scalar::kFloat32: r = Real<float>(raw, text, 9); break;
      case Scalar::kFloat64: r = Real<double>(raw, text, 17); break;
      case Scalar::kInvalid: return false;
    }
    out->append(text, r.ptr);
    return true;
  }

 private:
  template <typename T>
  static std::to_chars_result Int(const std::array<unsigned char, 8>& raw, char* text, uint64_t* as_count) {
    T v;
    std::memcpy(&v, raw.data(), sizeof(T));
    if (as_count != nullptr) *as_count = v < 0 ? 0 : static_cast<uint64_t>(v);
    return std::to_chars(text, text + 32, v);
  }
  template <typename T>
  static std::to_chars_result Real(const std::array<unsigned char, 8>& raw, char* text, int digits) {
    T v;
    std::memcpy(&v, raw.data(), sizeof(T));
    return std::to_chars(text, text + 32, v, std::chars_format::general, digits);
  }

  std::string_view body_;
  bool big_endian_;
  size_t pos_ = 0;
};

}  // namespace

bool AssimpMisreadsBinaryPly(std::string_view bytes) {
  if (bytes.substr(0, 3) != "ply") return false;
  const size_t end = bytes.find(kEndHeader);
  if (end == std::string_view::npos || end + kEndHeader.size() >= bytes.size()) return false;
  const std::string_view header = bytes.substr(0, end);
  const bool binary = header.find("binary_little_endian") != std::string_view::npos ||
                      header.find("binary_big_endian") != std::string_view::npos;
  return binary && bytes[end + kEndHeader.size()] == '\n';
}

Result<std::string> BinaryPlyToAscii(std::string_view bytes) {
  const size_t end = bytes.find(kEndHeader);
  if (bytes.substr(0, 3) != "ply" || end == std::string_view::npos) return InvalidInput("not a PLY header");
  std::string out;
  out.reserve(bytes.size() * 3);
  std::vector<Element> elements;
  bool big_endian = false, have_format = false;
  const std::string_view header = bytes.substr(0, end);
  for (size_t pos = 0; pos < header.size();) {
    const size_t eol = std::min(header.find('\n', pos), header.size());
    const std::string_view line = header.substr(pos, eol - pos);
    pos = eol + 1;
    const auto w = Words(line);
    if (!w.empty() && w[0] == "format") {
      if (w.size() < 2 || (w[1] != "binary_little_endian" && w[1] != "binary_big_endian")) {
        return InvalidInput("not a binary PLY");
      }
      big_endian = w[1] == "binary_big_endian";
      have_format = true;
      out += "format ascii 1.0\n";
      continue;
    }
    if (!w.empty() && w[0] == "element") {
      Element e;
      if (w.size() < 3 || std::from_chars(w[2].data(), w[2].data() + w[2].size(), e.count).ec != std::errc()) {
        return InvalidInput("malformed element line");
      }
      elements.push_back(e);
    } else if (!w.empty() && w[0] == "property") {
      if (elements.empty()) return InvalidInput("property before any element");
      Property p;
      p.is_list = w.size() >= 5 && w[1] == "list";
      if (p.is_list) {
        p.count_type = ParseScalar(w[2]);
        p.value_type = ParseScalar(w[3]);
      } else if (w.size() >= 3) {
        p.value_type = ParseScalar(w[1]);
      }
      if (p.value_type == Scalar::kInvalid || (p.is_list && p.count_type == Scalar::kInvalid)) {
        return InvalidInput("unknown property type in line '" + std::string(line) + "'");
      }
      elements.back().properties.push_back(p);
    }
    out.append(line);
    out += '\n';
  }
  if (!have_format) return InvalidInput("PLY header has no format line");
  out += kEndHeader;
  BodyReader body(bytes.substr(end + kEndHeader.size()), big_endian);
  const Status truncated = InvalidInput("binary PLY body is shorter than its header declares");
  for (const Element& e : elements) {
    for (uint64_t i = 0; i < e.count; ++i) {
      for (size_t k = 0; k < e.properties.size(); ++k) {
        const Property& p = e.properties[k];
        if (k > 0) out += ' ';
        if (!p.is_list) {
          if (!body.Print(p.value_type, &out)) return truncated;
          continue;
        }
        uint64_t n = 0;
        if (!body.Print(p.count_type, &out, &n)) return truncated;
        for (uint64_t j = 0; j < n; ++j) {
          out += ' ';
          if (!body.Print(p.value_type, &out)) return truncated;
        }
      }
      out += '\n';
    }
  }
  return out;
}

}  // namespace perceptbench::mesh_io_internal
