#include <Eigen/SVD>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>

#include "datasets/bop/bop_io_internal.h"
#include "datasets/core/atomic_file.h"
#include "datasets/image_png.h"

namespace perceptbench::bop_internal {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

// ---------------------------------------------------------------- JSON writing helpers

Json Array(const double* v, int n) {
  Json a = Json::array();
  for (int i = 0; i < n; ++i) a.push_back(v[i]);
  return a;
}

// Row-major 3x3.
Json RotationJson(const Eigen::Matrix3d& R) {
  double v[9];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) v[3 * r + c] = R(r, c);
  return Array(v, 9);
}

Json TranslationMmJson(const Eigen::Vector3d& t_m) {
  const double v[3] = {t_m.x() * 1000.0, t_m.y() * 1000.0, t_m.z() * 1000.0};
  return Array(v, 3);
}

Json KJson(const CameraIntrinsics& k) {
  const double v[9] = {k.fx, 0.0, k.cx, 0.0, k.fy, k.cy, 0.0, 0.0, 1.0};
  return Array(v, 9);
}

Json BoxJson(const std::array<int, 4>& b) { return Json::array({b[0], b[1], b[2], b[3]}); }

// BOP's own style: one line per top-level key, keys in ascending numeric order.
std::string DumpTopLevel(const std::map<int, Json>& entries) {
  std::string out = "{\n";
  size_t i = 0;
  for (const auto& [key, value] : entries) {
    out += "  \"" + std::to_string(key) + "\": " + value.dump();
    out += (++i < entries.size()) ? ",\n" : "\n";
  }
  out += "}\n";
  return out;
}

// ---------------------------------------------------------------- JSON reading helpers

// A JSON value plus where it is: file and key path, for error messages.
struct At {
  const Json& j;
  const std::string& file;
  std::string path;

  At Key(const std::string& k) const { return {j.at(k), file, path.empty() ? "\"" + k + "\"" : path + "." + k}; }
  At Index(size_t i) const { return {j.at(i), file, path + "[" + std::to_string(i) + "]"}; }
  Status Error(const std::string& what) const {
    return InvalidInput(file + ": " + (path.empty() ? std::string("top level") : path) + ": " + what);
  }
  bool Has(const std::string& k) const { return j.is_object() && j.contains(k); }
  Status Require(const std::string& k) const {
    if (!j.is_object()) return Error("expected an object");
    if (!j.contains(k)) return Error("missing key '" + k + "'");
    return Status::Ok();
  }
};

Result<double> Number(const At& a) {
  if (!a.j.is_number()) return a.Error("expected a number");
  const double v = a.j.get<double>();
  if (!std::isfinite(v)) return a.Error("not finite");
  return v;
}

Result<int> Integer(const At& a) {
  if (!a.j.is_number_integer()) {
    // Some tools write integral values as floats (e.g. 12.0); accept those.
    if (a.j.is_number_float()) {
      const double v = a.j.get<double>();
      if (v == std::floor(v) && std::abs(v) < 2147483647.0) return static_cast<int>(v);
    }
    return a.Error("expected an integer");
  }
  const auto v = a.j.get<int64_t>();
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) return a.Error("out of range");
  return static_cast<int>(v);
}

Result<std::vector<double>> Numbers(const At& a, size_t n) {
  if (!a.j.is_array() || a.j.size() != n) return a.Error("expected an array of " + std::to_string(n) + " numbers");
  std::vector<double> v(n);
  for (size_t i = 0; i < n; ++i) {
    PB_ASSIGN_OR_RETURN(v[i], Number(a.Index(i)));
  }
  return v;
}

Result<double> NumberKey(const At& a, const std::string& k) {
  PB_RETURN_IF_ERROR(a.Require(k));
  return Number(a.Key(k));
}

Result<int> IntegerKey(const At& a, const std::string& k) {
  PB_RETURN_IF_ERROR(a.Require(k));
  return Integer(a.Key(k));
}

Result<std::vector<double>> NumbersKey(const At& a, const std::string& k, size_t n) {
  PB_RETURN_IF_ERROR(a.Require(k));
  return Numbers(a.Key(k), n);
}

Result<Json> ParseJsonFile(const std::string& path) {
  PB_ASSIGN_OR_RETURN(const std::string text, ReadFile(path));
  try {
    return Json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    return InvalidInput(path + ": JSON parse error at byte " + std::to_string(e.byte) + ": " + e.what());
  } catch (const nlohmann::json::exception& e) {  // out_of_range: a number like 1e999
    return InvalidInput(path + ": JSON parse error: " + e.what());
  }
}

// Top-level keys are decimal ids ("0", "12").
Result<int> IdKey(const std::string& key, const std::string& file) {
  if (key.empty() || key.size() > 9 || key.find_first_not_of("0123456789") != std::string::npos) {
    return InvalidInput(file + ": key \"" + key + "\" is not a non-negative integer id");
  }
  return std::stoi(key);
}

// A rotation from 9 row-major numbers; re-orthonormalised (SVD) when off by < 1e-2 (files store
// ~8 digits), rejected when further off.
Result<Eigen::Matrix3d> Rotation(const At& a, const std::vector<double>& v) {
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = v[3 * r + c];
  const double err = (R * R.transpose() - Eigen::Matrix3d::Identity()).norm();
  if (err > 1e-2 || R.determinant() <= 0) return a.Error("not a rotation matrix (|R R^T - I| = " + std::to_string(err) + ")");
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  return Eigen::Matrix3d(svd.matrixU() * svd.matrixV().transpose());
}

Result<Pose> PoseFrom(const At& obj, const std::string& r_key, const std::string& t_key) {
  PB_ASSIGN_OR_RETURN(const auto r, NumbersKey(obj, r_key, 9));
  PB_ASSIGN_OR_RETURN(const auto t, NumbersKey(obj, t_key, 3));
  PB_ASSIGN_OR_RETURN(const Eigen::Matrix3d R, Rotation(obj.Key(r_key), r));
  Pose T = Pose::Identity();
  T.linear() = R;
  T.translation() = Eigen::Vector3d(t[0], t[1], t[2]) / 1000.0;  // mm -> m
  return T;
}

Result<std::array<int, 4>> Box(const At& a, const std::string& k) {
  PB_RETURN_IF_ERROR(a.Require(k));
  const At b = a.Key(k);
  if (!b.j.is_array() || b.j.size() != 4) return b.Error("expected an array of 4 integers (x, y, w, h)");
  std::array<int, 4> out{};
  for (size_t i = 0; i < 4; ++i) {
    PB_ASSIGN_OR_RETURN(out[i], Integer(b.Index(i)));
  }
  return out;
}

// ---------------------------------------------------------------- images

Status WriteEncoded(const std::string& path, const cv::Mat& m) {
  std::vector<uchar> buf;
  try {
    if (!cv::imencode(".png", m, buf)) return IoError(path + ": PNG encoding failed");
  } catch (const cv::Exception& e) {
    return IoError(path + ": PNG encoding failed: " + e.what());
  }
  return WriteFileAtomic(path, std::string_view(reinterpret_cast<const char*>(buf.data()), buf.size()));
}

Result<cv::Mat> ReadDecoded(const std::string& path, int flags) {
  PB_ASSIGN_OR_RETURN(const std::string bytes, ReadFile(path));
  cv::Mat m;
  try {
    m = cv::imdecode(cv::Mat(1, static_cast<int>(bytes.size()), CV_8UC1, const_cast<char*>(bytes.data())), flags);
  } catch (const cv::Exception& e) {
    return InvalidInput(path + ": cannot decode image: " + e.what());
  }
  if (m.empty()) return InvalidInput(path + ": cannot decode image (corrupt or not an image)");
  return m;
}

}  // namespace

// ---------------------------------------------------------------- camera.json

std::string CameraJson(const BopCameraInfo& c) {
  // Keys sorted like bop_toolkit's inout.save_json.
  Json j;
  j["cx"] = c.intrinsics.cx;
  j["cy"] = c.intrinsics.cy;
  j["depth_scale"] = c.depth_scale;
  j["fx"] = c.intrinsics.fx;
  j["fy"] = c.intrinsics.fy;
  j["height"] = c.intrinsics.height;
  j["width"] = c.intrinsics.width;
  return j.dump(2) + "\n";
}

Result<BopCameraInfo> ParseCameraJson(const std::string& path) {
  PB_ASSIGN_OR_RETURN(const Json j, ParseJsonFile(path));
  const At a{j, path, ""};
  if (!j.is_object()) return a.Error("expected an object");
  BopCameraInfo c;
  PB_ASSIGN_OR_RETURN(c.intrinsics.cx, NumberKey(a, "cx"));
  PB_ASSIGN_OR_RETURN(c.intrinsics.cy, NumberKey(a, "cy"));
  PB_ASSIGN_OR_RETURN(c.intrinsics.fx, NumberKey(a, "fx"));
  PB_ASSIGN_OR_RETURN(c.intrinsics.fy, NumberKey(a, "fy"));
  PB_ASSIGN_OR_RETURN(c.intrinsics.width, IntegerKey(a, "width"));
  PB_ASSIGN_OR_RETURN(c.intrinsics.height, IntegerKey(a, "height"));
  PB_ASSIGN_OR_RETURN(c.depth_scale, NumberKey(a, "depth_scale"));
  if (c.intrinsics.width <= 0 || c.intrinsics.height <= 0) return a.Error("width and height must be positive");
  if (c.depth_scale <= 0) return a.Key("depth_scale").Error("must be positive");
  return c;
}

// ---------------------------------------------------------------- models_info.json

std::string ModelsInfoJson(const std::map<int, BopModelInfo>& models) {
  std::map<int, Json> entries;
  for (const auto& [id, m] : models) {
    Json j;
    j["diameter"] = m.diameter_m * 1000.0;
    j["min_x"] = m.min_m.x() * 1000.0;
    j["min_y"] = m.min_m.y() * 1000.0;
    j["min_z"] = m.min_m.z() * 1000.0;
    j["size_x"] = m.size_m.x() * 1000.0;
    j["size_y"] = m.size_m.y() * 1000.0;
    j["size_z"] = m.size_m.z() * 1000.0;
    Json cont = Json::array();
    Json disc = Json::array();
    for (const Symmetry& s : m.symmetries) {
      if (s.kind == Symmetry::Kind::kContinuous) {
        Json e;
        e["axis"] = Array(s.axis.data(), 3);
        const Eigen::Vector3d off = s.offset * 1000.0;
        e["offset"] = Array(off.data(), 3);
        cont.push_back(e);
      } else {
        Eigen::Matrix4d T = s.transform;
        T.block<3, 1>(0, 3) *= 1000.0;  // translation in mm
        double v[16];
        for (int r = 0; r < 4; ++r)
          for (int c = 0; c < 4; ++c) v[4 * r + c] = T(r, c);  // row-major
        disc.push_back(Array(v, 16));
      }
    }
    // BOP omits the symmetry keys for objects without symmetries.
    if (!cont.empty()) j["symmetries_continuous"] = cont;
    if (!disc.empty()) j["symmetries_discrete"] = disc;
    entries[id] = j;
  }
  return DumpTopLevel(entries);
}

Result<std::map<int, BopModelInfo>> ParseModelsInfoJson(const std::string& path) {
  PB_ASSIGN_OR_RETURN(const Json j, ParseJsonFile(path));
  const At top{j, path, ""};
  if (!j.is_object()) return top.Error("expected an object keyed by obj_id");
  std::map<int, BopModelInfo> out;
  for (auto it = j.begin(); it != j.end(); ++it) {
    PB_ASSIGN_OR_RETURN(const int id, IdKey(it.key(), path));
    const At a = top.Key(it.key());
    if (!a.j.is_object()) return a.Error("expected an object");
    BopModelInfo m;
    m.obj_id = id;
    PB_ASSIGN_OR_RETURN(const double d, NumberKey(a, "diameter"));
    m.diameter_m = d / 1000.0;
    const char* mins[3] = {"min_x", "min_y", "min_z"};
    const char* sizes[3] = {"size_x", "size_y", "size_z"};
    for (int k = 0; k < 3; ++k) {
      PB_ASSIGN_OR_RETURN(const double lo, NumberKey(a, mins[k]));
      PB_ASSIGN_OR_RETURN(const double sz, NumberKey(a, sizes[k]));
      m.min_m[k] = lo / 1000.0;
      m.size_m[k] = sz / 1000.0;
    }
    if (a.Has("symmetries_discrete")) {
      const At list = a.Key("symmetries_discrete");
      if (!list.j.is_array()) return list.Error("expected an array of 16-number arrays");
      for (size_t i = 0; i < list.j.size(); ++i) {
        PB_ASSIGN_OR_RETURN(const auto v, Numbers(list.Index(i), 16));
        Symmetry s;
        s.kind = Symmetry::Kind::kDiscrete;
        for (int r = 0; r < 4; ++r)
          for (int c = 0; c < 4; ++c) s.transform(r, c) = v[4 * r + c];
        s.transform.block<3, 1>(0, 3) /= 1000.0;
        m.symmetries.push_back(s);
      }
    }
    if (a.Has("symmetries_continuous")) {
      const At list = a.Key("symmetries_continuous");
      if (!list.j.is_array()) return list.Error("expected an array of {axis, offset}");
      for (size_t i = 0; i < list.j.size(); ++i) {
        const At e = list.Index(i);
        PB_ASSIGN_OR_RETURN(const auto axis, NumbersKey(e, "axis", 3));
        PB_ASSIGN_OR_RETURN(const auto off, NumbersKey(e, "offset", 3));
        Symmetry s;
        s.kind = Symmetry::Kind::kContinuous;
        s.axis = Eigen::Vector3d(axis[0], axis[1], axis[2]);
        if (s.axis.norm() < 1e-9) return e.Key("axis").Error("zero axis");
        s.axis.normalize();
        s.offset = Eigen::Vector3d(off[0], off[1], off[2]) / 1000.0;
        m.symmetries.push_back(s);
      }
    }
    out[id] = m;
  }
  return out;
}

// ---------------------------------------------------------------- scene files

std::string SceneCameraJson(const std::map<int, BopImageMeta>& images) {
  std::map<int, Json> entries;
  for (const auto& [im, m] : images) {
    Json j;
    j["cam_K"] = KJson(m.intrinsics);
    if (m.T_world_cam) {
      const Pose T_cam_world = m.T_world_cam->inverse();
      j["cam_R_w2c"] = RotationJson(T_cam_world.linear());
      j["cam_t_w2c"] = TranslationMmJson(T_cam_world.translation());
    }
    j["depth_scale"] = m.depth_scale;
    entries[im] = j;
  }
  return DumpTopLevel(entries);
}

std::string SceneGtJson(const std::map<int, BopImageMeta>& images) {
  std::map<int, Json> entries;
  for (const auto& [im, m] : images) {
    Json list = Json::array();
    for (const auto& g : m.gt) {
      Json j;
      j["cam_R_m2c"] = RotationJson(g.T_cam_obj.linear());
      j["cam_t_m2c"] = TranslationMmJson(g.T_cam_obj.translation());
      j["obj_id"] = g.obj_id;
      list.push_back(j);
    }
    entries[im] = list;
  }
  return DumpTopLevel(entries);
}

std::string SceneGtInfoJson(const std::map<int, BopImageMeta>& images) {
  std::map<int, Json> entries;
  for (const auto& [im, m] : images) {
    Json list = Json::array();
    for (const auto& g : m.gt_info) {
      Json j;
      j["bbox_obj"] = BoxJson(g.bbox_obj);
      j["bbox_visib"] = BoxJson(g.bbox_visib);
      j["px_count_all"] = g.px_count_all;
      j["px_count_valid"] = g.px_count_valid;
      j["px_count_visib"] = g.px_count_visib;
      j["visib_fract"] = g.visib_fract;
      list.push_back(j);
    }
    entries[im] = list;
  }
  return DumpTopLevel(entries);
}

Result<std::map<int, BopImageMeta>> ParseSceneFiles(const std::string& scene_dir, const BopCameraInfo* camera) {
  std::map<int, BopImageMeta> images;
  const std::string cam_path = scene_dir + "/scene_camera.json";
  PB_ASSIGN_OR_RETURN(const Json cam, ParseJsonFile(cam_path));
  {
    const At top{cam, cam_path, ""};
    if (!cam.is_object()) return top.Error("expected an object keyed by im_id");
    for (auto it = cam.begin(); it != cam.end(); ++it) {
      PB_ASSIGN_OR_RETURN(const int im, IdKey(it.key(), cam_path));
      const At a = top.Key(it.key());
      if (!a.j.is_object()) return a.Error("expected an object");
      BopImageMeta m;
      m.im_id = im;
      if (camera != nullptr) {
        m.intrinsics.width = camera->intrinsics.width;
        m.intrinsics.height = camera->intrinsics.height;
      } else {
        m.intrinsics.width = m.intrinsics.height = 0;  // set from the images by ReadFrame
      }
      PB_ASSIGN_OR_RETURN(const auto K, NumbersKey(a, "cam_K", 9));
      m.intrinsics.fx = K[0];
      m.intrinsics.cx = K[2];
      m.intrinsics.fy = K[4];
      m.intrinsics.cy = K[5];
      if (!(K[0] > 0 && K[4] > 0)) return a.Key("cam_K").Error("fx and fy must be positive");
      PB_ASSIGN_OR_RETURN(m.depth_scale, NumberKey(a, "depth_scale"));
      if (m.depth_scale <= 0) return a.Key("depth_scale").Error("must be positive");
      const bool has_r = a.Has("cam_R_w2c"), has_t = a.Has("cam_t_w2c");
      if (has_r != has_t) return a.Error("cam_R_w2c and cam_t_w2c must be given together");
      if (has_r) {
        PB_ASSIGN_OR_RETURN(const Pose T_cam_world, PoseFrom(a, "cam_R_w2c", "cam_t_w2c"));
        m.T_world_cam = T_cam_world.inverse();
      }
      images[im] = m;
    }
  }
  const std::string gt_path = scene_dir + "/scene_gt.json";
  PB_ASSIGN_OR_RETURN(const Json gt, ParseJsonFile(gt_path));
  {
    const At top{gt, gt_path, ""};
    if (!gt.is_object()) return top.Error("expected an object keyed by im_id");
    for (auto it = gt.begin(); it != gt.end(); ++it) {
      PB_ASSIGN_OR_RETURN(const int im, IdKey(it.key(), gt_path));
      const At list = top.Key(it.key());
      auto found = images.find(im);
      if (found == images.end()) return list.Error("image has no entry in scene_camera.json");
      if (!list.j.is_array()) return list.Error("expected an array of ground-truth objects");
      for (size_t i = 0; i < list.j.size(); ++i) {
        const At e = list.Index(i);
        BopGtInstance g;
        PB_ASSIGN_OR_RETURN(g.obj_id, IntegerKey(e, "obj_id"));
        if (g.obj_id < 1) return e.Key("obj_id").Error("must be >= 1");
        PB_ASSIGN_OR_RETURN(g.T_cam_obj, PoseFrom(e, "cam_R_m2c", "cam_t_m2c"));
        found->second.gt.push_back(g);
      }
    }
  }
  const std::string info_path = scene_dir + "/scene_gt_info.json";
  if (fs::exists(info_path)) {
    PB_ASSIGN_OR_RETURN(const Json info, ParseJsonFile(info_path));
    const At top{info, info_path, ""};
    if (!info.is_object()) return top.Error("expected an object keyed by im_id");
    for (auto it = info.begin(); it != info.end(); ++it) {
      PB_ASSIGN_OR_RETURN(const int im, IdKey(it.key(), info_path));
      const At list = top.Key(it.key());
      auto found = images.find(im);
      if (found == images.end()) return list.Error("image has no entry in scene_camera.json");
      if (!list.j.is_array()) return list.Error("expected an array");
      if (list.j.size() != found->second.gt.size()) {
        return list.Error(std::to_string(list.j.size()) + " entries but scene_gt.json has " +
                          std::to_string(found->second.gt.size()));
      }
      for (size_t i = 0; i < list.j.size(); ++i) {
        const At e = list.Index(i);
        BopGtInfo g;
        PB_ASSIGN_OR_RETURN(g.bbox_obj, Box(e, "bbox_obj"));
        PB_ASSIGN_OR_RETURN(g.bbox_visib, Box(e, "bbox_visib"));
        PB_ASSIGN_OR_RETURN(g.px_count_all, IntegerKey(e, "px_count_all"));
        PB_ASSIGN_OR_RETURN(g.px_count_valid, IntegerKey(e, "px_count_valid"));
        PB_ASSIGN_OR_RETURN(g.px_count_visib, IntegerKey(e, "px_count_visib"));
        PB_ASSIGN_OR_RETURN(g.visib_fract, NumberKey(e, "visib_fract"));
        found->second.gt_info.push_back(g);
      }
    }
  }
  return images;
}

// ---------------------------------------------------------------- images

Status WriteDepthPng(const std::string& path, const DepthImage& depth, double depth_scale_mm) {
  PB_CHECK(depth.channels == 1);
  if (!(depth_scale_mm > 0) || !std::isfinite(depth_scale_mm)) {
    return InvalidInput(path + ": depth_scale_mm must be positive, got " + std::to_string(depth_scale_mm));
  }
  cv::Mat m(depth.height, depth.width, CV_16UC1);
  const double units_per_m = 1000.0 / depth_scale_mm;
  for (int v = 0; v < depth.height; ++v) {
    auto* row = m.ptr<uint16_t>(v);
    for (int u = 0; u < depth.width; ++u) {
      const float d = depth.data[size_t(v) * depth.width + u];
      if (!(d > 0) || !std::isfinite(d)) {  // 0, negative, NaN: no return
        row[u] = 0;
        continue;
      }
      const double q = std::round(d * units_per_m);
      if (q > 65535.0) {
        return InvalidInput(path + ": depth " + std::to_string(d) + " m at pixel (" + std::to_string(u) + ", " +
                            std::to_string(v) + ") exceeds the 16-bit range at depth_scale " +
                            std::to_string(depth_scale_mm) + " mm (max " +
                            std::to_string(65535.0 / units_per_m) + " m); use a larger depth_scale");
      }
      row[u] = static_cast<uint16_t>(q);
    }
  }
  return WriteEncoded(path, m);
}

Result<DepthImage> ReadDepthPng(const std::string& path, double depth_scale_mm) {
  PB_ASSIGN_OR_RETURN(const cv::Mat m, ReadDecoded(path, cv::IMREAD_ANYDEPTH | cv::IMREAD_GRAYSCALE));
  if (m.type() != CV_16UC1) return InvalidInput(path + ": depth image is not 16-bit single channel");
  DepthImage d(m.cols, m.rows, 1, 0.0f);
  const double m_per_unit = depth_scale_mm / 1000.0;
  for (int v = 0; v < m.rows; ++v) {
    const auto* row = m.ptr<uint16_t>(v);
    for (int u = 0; u < m.cols; ++u) d.data[size_t(v) * m.cols + u] = static_cast<float>(row[u] * m_per_unit);
  }
  return d;
}

Status WriteRgbPng(const std::string& path, const RgbImage& rgb) {
  auto png = EncodeRgbPng(rgb);
  if (!png.ok()) return IoError(path + ": " + png.status().message());
  return WriteFileAtomic(path, *png);
}

Result<RgbImage> ReadRgbImage(const std::string& path) {
  PB_ASSIGN_OR_RETURN(const cv::Mat m, ReadDecoded(path, cv::IMREAD_COLOR));
  RgbImage rgb(m.cols, m.rows, 3);
  for (int v = 0; v < m.rows; ++v) {
    const auto* row = m.ptr<uint8_t>(v);
    uint8_t* dst = rgb.data.data() + size_t(v) * m.cols * 3;
    for (int u = 0; u < m.cols; ++u) {
      dst[3 * u + 0] = row[3 * u + 2];
      dst[3 * u + 1] = row[3 * u + 1];
      dst[3 * u + 2] = row[3 * u + 0];
    }
  }
  return rgb;
}

Status WriteMaskPng(const std::string& path, const MaskImage& mask, int value) {
  PB_CHECK(mask.channels == 1);
  cv::Mat m(mask.height, mask.width, CV_8UC1);
  for (int v = 0; v < mask.height; ++v) {
    auto* row = m.ptr<uint8_t>(v);
    for (int u = 0; u < mask.width; ++u) {
      const uint16_t x = mask.data[size_t(v) * mask.width + u];
      row[u] = (value < 0 ? x != 0 : x == value) ? 255 : 0;
    }
  }
  return WriteEncoded(path, m);
}

Result<MaskImage> ReadMaskPng(const std::string& path) {
  PB_ASSIGN_OR_RETURN(const cv::Mat m, ReadDecoded(path, cv::IMREAD_GRAYSCALE));
  MaskImage out(m.cols, m.rows, 1, 0);
  for (int v = 0; v < m.rows; ++v) {
    const auto* row = m.ptr<uint8_t>(v);
    for (int u = 0; u < m.cols; ++u) out.data[size_t(v) * m.cols + u] = row[u] != 0 ? 1 : 0;
  }
  return out;
}

}  // namespace perceptbench::bop_internal
