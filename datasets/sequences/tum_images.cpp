// TUM folder images (16-bit depth PNG, 8-bit colour) and camera.yaml.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <opencv2/imgcodecs.hpp>

#include "datasets/sequences/tum_files_internal.h"

namespace perceptbench::tum_internal {
namespace {

Result<cv::Mat> Decode(const std::string& path, int flags) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return NotFound(path + ": no such file");
  cv::Mat m;
  try {
    m = cv::imread(path, flags);
  } catch (const cv::Exception& e) {
    return InvalidInput(path + ": cannot decode: " + e.what());
  }
  if (m.empty()) return InvalidInput(path + ": cannot decode (not an image OpenCV reads)");
  return m;
}

}  // namespace

Result<std::string> EncodeDepthPng(const DepthImage& depth, double units_per_m) {
  if (depth.channels != 1 || depth.empty()) return InvalidInput("depth PNG: expected a non-empty 1-channel depth image");
  cv::Mat m(depth.height, depth.width, CV_16UC1);
  for (int v = 0; v < depth.height; ++v) {
    auto* row = m.ptr<uint16_t>(v);
    for (int u = 0; u < depth.width; ++u) {
      const double q = std::round(double(depth.data[size_t(v) * depth.width + u]) * units_per_m);
      row[u] = (q > 0 && q <= 65535.0) ? static_cast<uint16_t>(q) : 0;  // NaN fails both tests
    }
  }
  std::vector<uchar> bytes;
  if (!cv::imencode(".png", m, bytes)) return InternalError("depth PNG: encoding failed");
  return std::string(bytes.begin(), bytes.end());
}

Result<DepthImage> ReadDepthPng(const std::string& path, double units_per_m) {
  PB_ASSIGN_OR_RETURN(const cv::Mat m, Decode(path, cv::IMREAD_UNCHANGED));
  if (m.type() != CV_16UC1) {
    const int bits = m.depth() == CV_8U ? 8 : m.depth() == CV_16U ? 16 : 32;
    return InvalidInput(path + ": depth PNG is not 16-bit single channel (" + std::to_string(bits) + "-bit, " +
                        std::to_string(m.channels()) + " channel(s))");
  }
  DepthImage d(m.cols, m.rows, 1, 0.0f);
  for (int v = 0; v < m.rows; ++v) {
    const auto* row = m.ptr<uint16_t>(v);
    for (int u = 0; u < m.cols; ++u) d.data[size_t(v) * m.cols + u] = static_cast<float>(row[u] / units_per_m);
  }
  return d;
}


std::string FormatCameraYaml(const CameraIntrinsics& k, double depth_units_per_m) {
  char buf[512];
  std::snprintf(buf, sizeof(buf),
                "# Pinhole intrinsics of the registered rgb and depth images (pixels), depth PNG units per metre.\n"
                "width: %d\nheight: %d\nfx: %.17g\nfy: %.17g\ncx: %.17g\ncy: %.17g\ndepth_units_per_m: %.17g\n",
                k.width, k.height, k.fx, k.fy, k.cx, k.cy, depth_units_per_m);
  return buf;
}

Result<std::pair<CameraIntrinsics, double>> ParseCameraYaml(const std::string& path, double depth_units_per_m) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    return InvalidInput(path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!root.IsMap()) return InvalidInput(path + ":1: expected a map of width, height, fx, fy, cx, cy, depth_units_per_m");
  std::map<std::string, double> values = {{"width", 640}, {"height", 480}, {"depth_units_per_m", depth_units_per_m}};
  for (const auto& entry : root) {
    const std::string key = entry.first.as<std::string>("");
    const std::string at = path + ":" + std::to_string(entry.first.Mark().line + 1) + ": " + key + ": ";
    static const char* kKeys[] = {"width", "height", "fx", "fy", "cx", "cy", "depth_units_per_m"};
    if (std::find(std::begin(kKeys), std::end(kKeys), key) == std::end(kKeys)) {
      return InvalidInput(at + "unknown key; valid keys: width, height, fx, fy, cx, cy, depth_units_per_m");
    }
    double v = 0;
    if (!entry.second.IsScalar() || !YAML::convert<double>::decode(entry.second, v) || !std::isfinite(v)) {
      return InvalidInput(at + "expected a finite number");
    }
    const bool integer = key == "width" || key == "height";
    if ((integer && (v != std::floor(v) || v < 1 || v > 100000)) || (key != "cx" && key != "cy" && !(v > 0))) {
      return InvalidInput(at + (integer ? "expected a whole number of pixels in [1, 100000]" : "must be > 0"));
    }
    values[key] = v;
  }
  for (const char* key : {"fx", "fy", "cx", "cy"}) {
    if (!values.count(key)) return InvalidInput(path + ": " + key + ": missing (camera.yaml needs fx, fy, cx, cy)");
  }
  CameraIntrinsics k;
  k.width = static_cast<int>(values["width"]);
  k.height = static_cast<int>(values["height"]);
  k.fx = values["fx"];
  k.fy = values["fy"];
  k.cx = values["cx"];
  k.cy = values["cy"];
  return std::make_pair(k, values["depth_units_per_m"]);
}

}  // namespace perceptbench::tum_internal
