// PCD/PLY loading and PCD saving. The only translation unit of datasets/clouds that includes PCL's
// I/O headers (they are slow to compile). PCD goes through PCL after validation; PLY is parsed here
// (see LoadPly for why).
#include <fcntl.h>
#include <unistd.h>

#include <pcl/PCLPointCloud2.h>
#include <pcl/common/io.h>
#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <charconv>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <exception>
#include <filesystem>
#include <limits>
#include <sstream>

#include "datasets/core/data_files.h"
#include "datasets/clouds/cloud_header_scan.h"
#include "datasets/clouds/cloud_loader.h"
#include "datasets/core/atomic_file.h"

namespace perceptbench {
namespace {

namespace fs = std::filesystem;
using cloud_scan::PcdData;

int DatatypeSize(uint8_t datatype) {
  switch (datatype) {
    case pcl::PCLPointField::INT8:
    case pcl::PCLPointField::UINT8:
      return 1;
    case pcl::PCLPointField::INT16:
    case pcl::PCLPointField::UINT16:
      return 2;
    case pcl::PCLPointField::INT32:
    case pcl::PCLPointField::UINT32:
    case pcl::PCLPointField::FLOAT32:
      return 4;
    case pcl::PCLPointField::FLOAT64:
      return 8;
    default:
      return 0;
  }
}

// Reads element 0 of a numeric field as double.
double ReadAsDouble(const uint8_t* p, uint8_t datatype) {
  switch (datatype) {
    case pcl::PCLPointField::INT8: { int8_t v; std::memcpy(&v, p, 1); return v; }
    case pcl::PCLPointField::UINT8: { uint8_t v; std::memcpy(&v, p, 1); return v; }
    case pcl::PCLPointField::INT16: { int16_t v; std::memcpy(&v, p, 2); return v; }
    case pcl::PCLPointField::UINT16: { uint16_t v; std::memcpy(&v, p, 2); return v; }
    case pcl::PCLPointField::INT32: { int32_t v; std::memcpy(&v, p, 4); return v; }
    case pcl::PCLPointField::UINT32: { uint32_t v; std::memcpy(&v, p, 4); return v; }
    case pcl::PCLPointField::FLOAT32: { float v; std::memcpy(&v, p, 4); return v; }
    case pcl::PCLPointField::FLOAT64: { double v; std::memcpy(&v, p, 8); return v; }
    default: return std::nan("");
  }
}

// Converts PCL's generic cloud into PointXYZRGBL field by field (any numeric type for x/y/z/label),
// instead of pcl::fromPCLPointCloud2, which silently skips fields whose type does not match.
Status ConvertCloud(const pcl::PCLPointCloud2& c2, LoadedCloud* out) {
  const uint64_t n = uint64_t(c2.width) * c2.height;
  if (c2.data.size() != n * c2.point_step) {
    return InvalidInput("decoded data has " + std::to_string(c2.data.size()) + " bytes, expected " +
                        std::to_string(n * c2.point_step));
  }
  const pcl::PCLPointField* fx = nullptr;
  const pcl::PCLPointField* fy = nullptr;
  const pcl::PCLPointField* fz = nullptr;
  const pcl::PCLPointField* frgb = nullptr;
  const pcl::PCLPointField* flabel = nullptr;
  bool nx = false, ny = false, nz = false;
  out->fields = CloudFields();
  for (const auto& f : c2.fields) {
    out->fields.names.push_back(f.name);
    if (f.name == "_") continue;  // padding
    const int size = DatatypeSize(f.datatype);
    if (size == 0) return InvalidInput("field '" + f.name + "' has unknown datatype " + std::to_string(f.datatype));
    if (f.count < 1 || uint64_t(f.offset) + uint64_t(size) * f.count > c2.point_step) {
      return InvalidInput("field '" + f.name + "' lies outside the point (offset " + std::to_string(f.offset) +
                          ", point size " + std::to_string(c2.point_step) + ")");
    }
    if (f.name == "x") fx = &f;
    if (f.name == "y") fy = &f;
    if (f.name == "z") fz = &f;
    if (f.name == "rgb" || f.name == "rgba") frgb = &f;
    if (f.name == "label") flabel = &f;
    if (f.name == "normal_x") nx = true;
    if (f.name == "normal_y") ny = true;
    if (f.name == "normal_z") nz = true;
  }
  if (fx == nullptr || fy == nullptr || fz == nullptr) return InvalidInput("cloud has no x, y, z fields");
  if (frgb != nullptr && DatatypeSize(frgb->datatype) != 4) {
    return InvalidInput("field '" + frgb->name + "' is not 4 bytes (packed colour expected)");
  }
  out->fields.xyz = true;
  out->fields.rgb = frgb != nullptr;
  out->fields.alpha = frgb != nullptr && frgb->name == "rgba";
  out->fields.label = flabel != nullptr;
  out->fields.normals = nx && ny && nz;

  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZRGBL>>();
  cloud->width = c2.width;
  cloud->height = c2.height;
  cloud->resize(n);
  // resize() on a PCL cloud makes it 1-row; restore the organisation afterwards.
  cloud->width = c2.width;
  cloud->height = c2.height;
  size_t finite = 0;
  for (uint64_t i = 0; i < n; ++i) {
    const uint8_t* base = c2.data.data() + i * c2.point_step;
    pcl::PointXYZRGBL& p = (*cloud)[i];
    p.x = static_cast<float>(ReadAsDouble(base + fx->offset, fx->datatype));
    p.y = static_cast<float>(ReadAsDouble(base + fy->offset, fy->datatype));
    p.z = static_cast<float>(ReadAsDouble(base + fz->offset, fz->datatype));
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) ++finite;
    if (frgb != nullptr) {
      uint32_t rgba;
      std::memcpy(&rgba, base + frgb->offset, 4);
      if (!out->fields.alpha) rgba |= 0xff000000u;  // "rgb" carries no alpha: opaque
      p.rgba = rgba;
    } else {
      p.rgba = 0xffffffffu;  // no colour: opaque white
    }
    if (flabel != nullptr) {
      const double l = ReadAsDouble(base + flabel->offset, flabel->datatype);
      if (!(l >= 0.0 && l <= 4294967295.0) || l != std::floor(l)) {
        return InvalidInput("point " + std::to_string(i) + " has label " + std::to_string(l) +
                            " (not a non-negative integer)");
      }
      p.label = static_cast<uint32_t>(l);
    } else {
      p.label = 0;
    }
  }
  cloud->is_dense = finite == n;
  out->width = c2.width;
  out->height = c2.height;
  out->organized = c2.height > 1;
  out->num_points = n;
  out->finite_points = finite;
  out->is_dense = finite == n;
  out->cloud = std::move(cloud);
  return Status::Ok();
}

Result<LoadedCloud> LoadPcdBytes(std::string_view bytes, const CloudLoadOptions& options) {
  PB_ASSIGN_OR_RETURN(const cloud_scan::PcdHeader h, cloud_scan::ScanPcd(bytes, options.max_data_bytes));
  LoadedCloud out;
  out.encoding = h.data == PcdData::kAscii    ? CloudEncoding::kPcdAscii
                 : h.data == PcdData::kBinary ? CloudEncoding::kPcdBinary
                                              : CloudEncoding::kPcdBinaryCompressed;
  if (h.points == 0) {
    // A valid, empty cloud: nothing for PCL to decode. Keep the header's field list and layout.
    pcl::PCLPointCloud2 empty;
    empty.width = static_cast<uint32_t>(h.width);
    empty.height = static_cast<uint32_t>(h.height);
    uint32_t offset = 0;
    for (const auto& f : h.fields) {
      pcl::PCLPointField pf;
      pf.name = f.name;
      pf.offset = offset;
      pf.count = static_cast<uint32_t>(f.count);
      pf.datatype = static_cast<uint8_t>(pcl::getFieldType(f.size, f.type));
      offset += static_cast<uint32_t>(f.size * f.count);
      empty.fields.push_back(pf);
    }
    empty.point_step = offset;
    PB_RETURN_IF_ERROR(ConvertCloud(empty, &out));
    return out;
  }
  pcl::PCLPointCloud2 c2;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  int pcd_version = 0, data_type = 0;
  unsigned int data_idx = 0;
  pcl::PCDReader reader;
  try {
    // Only the validated header goes to readHeader (it allocates POINTS x point size: bounded above).
    std::istringstream header(std::string(bytes.substr(0, h.data_offset)));
    if (reader.readHeader(header, c2, origin, orientation, pcd_version, data_type, data_idx) < 0) {
      return InvalidInput("PCL rejected the PCD header");
    }
  } catch (const std::exception& e) {
    return InvalidInput(std::string("PCL failed on the PCD header: ") + e.what());
  }
  // Cross-check PCL's reading of the header against ours before it touches the body.
  const int expected_type = h.data == PcdData::kAscii ? 0 : h.data == PcdData::kBinary ? 1 : 2;
  if (c2.width != h.width || c2.height != h.height || c2.point_step != h.point_step ||
      c2.fields.size() != h.fields.size() || data_type != expected_type || data_idx != h.data_offset ||
      c2.data.size() != h.points * h.point_step) {
    return InvalidInput("PCL read the PCD header differently from the validator (ambiguous header)");
  }
  try {
    int rc = 0;
    if (h.data == PcdData::kAscii) {
      std::istringstream body(std::string(bytes.substr(h.data_offset)));
      rc = reader.readBodyASCII(body, c2, pcd_version);
    } else {
      // From our in-memory copy, never an mmap of the file (a truncated mmap raises SIGBUS).
      rc = reader.readBodyBinary(reinterpret_cast<const unsigned char*>(bytes.data()), c2, pcd_version,
                                 h.data == PcdData::kBinaryCompressed, data_idx);
    }
    if (rc < 0) return InvalidInput("PCL could not decode the PCD body (corrupt or truncated data)");
  } catch (const std::exception& e) {
    return InvalidInput(std::string("PCL failed on the PCD body: ") + e.what());
  }
  PB_RETURN_IF_ERROR(ConvertCloud(c2, &out));
  return out;
}

// ---- PLY: parsed here, not by pcl::PLYReader. PCL 1.13's PLY reader aborts on an assert for a
// vertex with green/blue but no red (found by tests/fuzz/cloud_loader_fuzzer), sizes its buffer from
// "obj_info num_cols/num_rows" in 32-bit arithmetic, reserves 255 (or 2^32-1) slots per vertex list
// property, and throws on malformed input (CVE-2024-53432). The header is validated by ScanPly; the
// body is read with bounds checks on every value.

class PlyCursor {
 public:
  PlyCursor(std::string_view bytes, size_t pos, cloud_scan::PlyFormat format)
      : b_(bytes), pos_(pos), format_(format) {}

  // Reads one value of PLY type `type` as double. False at end of data or on a malformed token.
  bool Read(const std::string& type, double* out) {
    if (format_ == cloud_scan::PlyFormat::kAscii) return ReadToken(out);
    const int size = cloud_scan::PlyTypeSize(type);
    if (size == 0 || b_.size() - pos_ < size_t(size)) return false;
    unsigned char raw[8];
    std::memcpy(raw, b_.data() + pos_, size);
    pos_ += size;
    if (format_ == cloud_scan::PlyFormat::kBinaryBigEndian) std::reverse(raw, raw + size);
    if (type == "char" || type == "int8") { int8_t v; std::memcpy(&v, raw, 1); *out = v; }
    else if (type == "uchar" || type == "uint8") { uint8_t v; std::memcpy(&v, raw, 1); *out = v; }
    else if (type == "short" || type == "int16") { int16_t v; std::memcpy(&v, raw, 2); *out = v; }
    else if (type == "ushort" || type == "uint16") { uint16_t v; std::memcpy(&v, raw, 2); *out = v; }
    else if (type == "int" || type == "int32") { int32_t v; std::memcpy(&v, raw, 4); *out = v; }
    else if (type == "uint" || type == "uint32") { uint32_t v; std::memcpy(&v, raw, 4); *out = v; }
    else if (type == "float" || type == "float32") { float v; std::memcpy(&v, raw, 4); *out = v; }
    else { double v; std::memcpy(&v, raw, 8); *out = v; }
    return true;
  }

  // Skips one property (list: its count, then that many items).
  bool Skip(const cloud_scan::PlyProperty& p) {
    double v = 0;
    if (!p.is_list) return Read(p.type, &v);
    if (!Read(p.count_type, &v) || !(v >= 0) || v != std::floor(v)) return false;
    const uint64_t n = static_cast<uint64_t>(v);
    if (format_ != cloud_scan::PlyFormat::kAscii) {
      const uint64_t bytes = n * uint64_t(cloud_scan::PlyTypeSize(p.type));
      if (b_.size() - pos_ < bytes) return false;
      pos_ += bytes;
      return true;
    }
    for (uint64_t i = 0; i < n; ++i) {
      if (!Read(p.type, &v)) return false;
    }
    return true;
  }

 private:
  bool ReadToken(double* out) {
    while (pos_ < b_.size() && std::isspace(static_cast<unsigned char>(b_[pos_]))) ++pos_;
    size_t end = pos_;
    while (end < b_.size() && !std::isspace(static_cast<unsigned char>(b_[end]))) ++end;
    if (end == pos_) return false;
    std::string_view tok = b_.substr(pos_, end - pos_);
    pos_ = end;
    if (tok.size() > 1 && tok[0] == '+') tok.remove_prefix(1);  // from_chars rejects a leading '+'

    if (tok == "nan" || tok == "NaN" || tok == "-nan") {
      *out = std::numeric_limits<double>::quiet_NaN();
      return true;
    }
    const auto r = std::from_chars(tok.data(), tok.data() + tok.size(), *out);
    return r.ec == std::errc() && r.ptr == tok.data() + tok.size();
  }

  std::string_view b_;
  size_t pos_;
  cloud_scan::PlyFormat format_;
};

// 0-255 colour channel from an integer property, or from a float one (taken as 0-255, clamped).
uint8_t ColourByte(double v) {
  if (!std::isfinite(v)) return 0;
  return static_cast<uint8_t>(std::lround(std::min(255.0, std::max(0.0, v))));
}

Result<LoadedCloud> LoadPly(std::string_view bytes, const CloudLoadOptions& options) {
  PB_ASSIGN_OR_RETURN(const cloud_scan::PlyHeader h, cloud_scan::ScanPly(bytes, options.max_data_bytes));
  LoadedCloud out;
  out.encoding = h.format == cloud_scan::PlyFormat::kAscii ? CloudEncoding::kPlyAscii : CloudEncoding::kPlyBinary;
  PlyCursor cur(bytes, h.body_offset, h.format);
  // Elements before the vertex element are skipped; those after it are not read at all.
  for (size_t e = 0; e < h.vertex_element; ++e) {
    const auto& el = h.elements[e];
    for (uint64_t i = 0; i < el.count; ++i) {
      for (const auto& p : el.properties) {
        if (!cur.Skip(p)) return InvalidInput("truncated or malformed PLY element '" + el.name + "' entry " + std::to_string(i));
      }
    }
  }
  const auto& vertex = h.elements[h.vertex_element];
  enum Role { kSkip, kX, kY, kZ, kR, kG, kB, kA, kLabel };
  std::vector<Role> roles;
  bool has_r = false, has_g = false, has_b = false, has_a = false, nx = false, ny = false, nz = false;
  for (const auto& p : vertex.properties) {
    Role role = kSkip;
    if (!p.is_list) {
      if (p.name == "x") role = kX;
      if (p.name == "y") role = kY;
      if (p.name == "z") role = kZ;
      if (p.name == "red" || p.name == "diffuse_red") role = kR, has_r = true;
      if (p.name == "green" || p.name == "diffuse_green") role = kG, has_g = true;
      if (p.name == "blue" || p.name == "diffuse_blue") role = kB, has_b = true;
      if (p.name == "alpha") role = kA, has_a = true;
      if (p.name == "label") role = kLabel;
      nx = nx || p.name == "nx" || p.name == "normal_x";
      ny = ny || p.name == "ny" || p.name == "normal_y";
      nz = nz || p.name == "nz" || p.name == "normal_z";
    }
    roles.push_back(role);
    out.fields.names.push_back(p.name);
  }
  const bool rgb = has_r && has_g && has_b;  // a partial colour set is ignored
  out.fields.xyz = true;
  out.fields.rgb = rgb;
  out.fields.alpha = rgb && has_a;
  out.fields.label = std::find(roles.begin(), roles.end(), kLabel) != roles.end();
  out.fields.normals = nx && ny && nz;

  const uint64_t n = h.vertex_count;
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZRGBL>>();
  cloud->resize(n);
  size_t finite = 0;
  for (uint64_t i = 0; i < n; ++i) {
    pcl::PointXYZRGBL& pt = (*cloud)[i];
    uint8_t r = 255, g = 255, b = 255, a = 255;
    pt.label = 0;
    for (size_t k = 0; k < vertex.properties.size(); ++k) {
      const auto& p = vertex.properties[k];
      if (roles[k] == kSkip) {
        if (!cur.Skip(p)) return InvalidInput("truncated or malformed PLY vertex " + std::to_string(i));
        continue;
      }
      double v = 0;
      if (!cur.Read(p.type, &v)) {
        return InvalidInput("truncated or malformed PLY vertex " + std::to_string(i) + " property '" + p.name + "'");
      }
      switch (roles[k]) {
        case kX: pt.x = static_cast<float>(v); break;
        case kY: pt.y = static_cast<float>(v); break;
        case kZ: pt.z = static_cast<float>(v); break;
        case kR: r = ColourByte(v); break;
        case kG: g = ColourByte(v); break;
        case kB: b = ColourByte(v); break;
        case kA: a = ColourByte(v); break;
        case kLabel:
          if (!(v >= 0.0 && v <= 4294967295.0) || v != std::floor(v)) {
            return InvalidInput("PLY vertex " + std::to_string(i) + " has label " + std::to_string(v) +
                                " (not a non-negative integer)");
          }
          pt.label = static_cast<uint32_t>(v);
          break;
        case kSkip: break;
      }
    }
    if (rgb) {
      pt.r = r;
      pt.g = g;
      pt.b = b;
      pt.a = out.fields.alpha ? a : 255;
    } else {
      pt.rgba = 0xffffffffu;
    }
    if (std::isfinite(pt.x) && std::isfinite(pt.y) && std::isfinite(pt.z)) ++finite;
  }
  // Organized when obj_info gives num_cols x num_rows = vertex count (PCL's PLY convention).
  uint64_t width = n, height = 1;
  if (h.obj_info_cols > 0 && h.obj_info_rows > 1 && h.obj_info_cols * h.obj_info_rows == n) {
    width = h.obj_info_cols;
    height = h.obj_info_rows;
  }
  cloud->width = static_cast<uint32_t>(width);
  cloud->height = static_cast<uint32_t>(height);
  cloud->is_dense = finite == n;
  out.width = cloud->width;
  out.height = cloud->height;
  out.organized = height > 1;
  out.num_points = n;
  out.finite_points = finite;
  out.is_dense = finite == n;
  out.cloud = std::move(cloud);
  return out;
}

std::string LowerExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

// Runs a PCL writer on a temp file beside `path`, fsyncs it and renames it over `path`.
template <typename WriteFn>
Status WriteViaTempFile(const std::string& path, WriteFn write) {
  const fs::path target(path);
  std::error_code ec;
  if (target.has_parent_path()) {
    fs::create_directories(target.parent_path(), ec);
    if (ec) return IoError(path + ": cannot create directory: " + ec.message());
  }
  static std::atomic<unsigned> counter{0};
  const std::string tmp = path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
  int rc = -1;
  try {
    rc = write(tmp);
  } catch (const std::exception& e) {
    ::unlink(tmp.c_str());
    return IoError(path + ": PCL writer threw: " + e.what());
  }
  if (rc < 0) {
    ::unlink(tmp.c_str());
    return IoError(path + ": PCL could not write the file");
  }
  const int fd = ::open(tmp.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0 || ::fsync(fd) != 0) {
    const std::string err = std::strerror(errno);
    if (fd >= 0) ::close(fd);
    ::unlink(tmp.c_str());
    return IoError(tmp + ": fsync failed: " + err);
  }
  ::close(fd);
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string err = std::strerror(errno);
    ::unlink(tmp.c_str());
    return IoError(path + ": rename failed: " + err);
  }
  const std::string dir = target.has_parent_path() ? target.parent_path().string() : ".";
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);  // best effort
    ::close(dfd);
  }
  return Status::Ok();
}

}  // namespace

const char* CloudEncodingName(CloudEncoding e) {
  switch (e) {
    case CloudEncoding::kPcdAscii: return "pcd_ascii";
    case CloudEncoding::kPcdBinary: return "pcd_binary";
    case CloudEncoding::kPcdBinaryCompressed: return "pcd_binary_compressed";
    case CloudEncoding::kPlyAscii: return "ply_ascii";
    case CloudEncoding::kPlyBinary: return "ply_binary";
  }
  return "unknown";
}

Result<LoadedCloud> LoadPcdFromMemory(std::string_view bytes, const std::string& name,
                                      const CloudLoadOptions& options) {
  Result<LoadedCloud> r = LoadPcdBytes(bytes, options);
  if (!r.ok()) return r.status().WithContext(name);
  r->path = name;
  return r;
}

Result<LoadedCloud> LoadCloud(const std::string& path, const CloudLoadOptions& options) {
  if (fs::is_directory(path)) return InvalidInput(path + ": is a directory, not a cloud file");
  PB_ASSIGN_OR_RETURN(const std::string bytes, ReadFile(path));
  RecordDataFileRead(path);
  const std::string ext = LowerExtension(path);
  const bool is_ply = ext == ".ply" || (ext != ".pcd" && bytes.compare(0, 3, "ply") == 0);
  Result<LoadedCloud> r = is_ply ? LoadPly(bytes, options) : LoadPcdBytes(bytes, options);
  if (!r.ok()) return r.status().WithContext(path);
  r->path = path;
  return r;
}

template <typename PointT>
Status SavePcd(const pcl::PointCloud<PointT>& cloud, const std::string& path, PcdEncoding encoding) {
  if (cloud.empty()) return InvalidInput(path + ": cannot save an empty cloud");
  if (size_t(cloud.width) * cloud.height != cloud.size()) {
    return InvalidInput(path + ": cloud width x height (" + std::to_string(cloud.width) + " x " +
                        std::to_string(cloud.height) + ") != size " + std::to_string(cloud.size()));
  }
  pcl::PCLPointCloud2 c2;
  pcl::toPCLPointCloud2(cloud, c2);
  pcl::PCDWriter writer;
  switch (encoding) {
    case PcdEncoding::kBinaryCompressed: {
      std::ostringstream os;
      try {
        if (writer.writeBinaryCompressed(os, c2) < 0) return IoError(path + ": PCL could not compress the cloud");
      } catch (const std::exception& e) {
        return IoError(path + ": PCL writer threw: " + e.what());
      }
      return WriteFileAtomic(path, os.str());
    }
    case PcdEncoding::kBinary:
      return WriteViaTempFile(path, [&](const std::string& tmp) { return writer.writeBinary(tmp, c2); });
    case PcdEncoding::kAscii:
      // 9 significant digits round-trip every float exactly.
      return WriteViaTempFile(path, [&](const std::string& tmp) {
        return writer.writeASCII(tmp, c2, Eigen::Vector4f::Zero(), Eigen::Quaternionf::Identity(), 9);
      });
  }
  return InternalError("unknown PcdEncoding");
}

template Status SavePcd(const pcl::PointCloud<pcl::PointXYZ>&, const std::string&, PcdEncoding);
template Status SavePcd(const pcl::PointCloud<pcl::PointXYZRGB>&, const std::string&, PcdEncoding);
template Status SavePcd(const pcl::PointCloud<pcl::PointXYZRGBA>&, const std::string&, PcdEncoding);
template Status SavePcd(const pcl::PointCloud<pcl::PointXYZRGBL>&, const std::string&, PcdEncoding);
template Status SavePcd(const pcl::PointCloud<pcl::PointNormal>&, const std::string&, PcdEncoding);
template Status SavePcd(const pcl::PointCloud<pcl::PointXYZRGBNormal>&, const std::string&, PcdEncoding);

}  // namespace perceptbench
