#include "methods/p04_edgelets/depth_regions.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "datasets/core/param_checks.h"

namespace perceptbench::p04 {

Status DepthRegionParams::Validate() const {
  PB_RETURN_IF_ERROR(params::RequireInRange("foreground_m", foreground_m, 0.0, 10.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("min_area_px", min_area_px, 1, 100000000));
  PB_RETURN_IF_ERROR(params::RequireInRange("margin_px", margin_px, 0, 10000));
  return Status::Ok();
}

Result<DepthRegions> DepthSearchRegions(const DepthImage& frame, const DepthImage& background,
                                        const DepthRegionParams& p) {
  if (frame.width != background.width || frame.height != background.height || frame.channels != 1 ||
      background.channels != 1 || frame.data.empty()) {
    return InvalidInput("depth search boxes: the frame (" + std::to_string(frame.width) + " x " +
                        std::to_string(frame.height) + ") and the empty scene (" + std::to_string(background.width) +
                        " x " + std::to_string(background.height) + ") need one depth channel of one size");
  }
  cv::Mat mask(frame.height, frame.width, CV_8U, cv::Scalar(0));
  for (int v = 0; v < frame.height; ++v) {
    for (int u = 0; u < frame.width; ++u) {
      const float z = frame.at(u, v), b = background.at(u, v);
      if (z > 0 && std::isfinite(z) && (!(b > 0) || b - z > p.foreground_m)) mask.at<uchar>(v, u) = 1;
    }
  }
  cv::Mat labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  // Components in order of their first pixel (row-major): OpenCV numbers them so already.
  DepthRegions out;
  std::vector<int> index(size_t(count), -1);
  for (int k = 1; k < count; ++k) {
    if (stats.at<int>(k, cv::CC_STAT_AREA) < p.min_area_px) continue;
    const int u0 = stats.at<int>(k, cv::CC_STAT_LEFT), v0 = stats.at<int>(k, cv::CC_STAT_TOP);
    const int u1 = u0 + stats.at<int>(k, cv::CC_STAT_WIDTH), v1 = v0 + stats.at<int>(k, cv::CC_STAT_HEIGHT);
    index[size_t(k)] = int(out.boxes.size());
    out.boxes.push_back({double(std::max(0, u0 - p.margin_px)), double(std::max(0, v0 - p.margin_px)),
                         double(std::min(frame.width, u1 + p.margin_px)),
                         double(std::min(frame.height, v1 + p.margin_px))});
  }
  out.component = Image<int>(frame.width, frame.height, 1, -1);
  for (int v = 0; v < frame.height; ++v) {
    for (int u = 0; u < frame.width; ++u) out.component.at(u, v) = index[size_t(labels.at<int>(v, u))];
  }
  return out;
}

Result<std::vector<ImageBox>> DepthSearchBoxes(const DepthImage& frame, const DepthImage& background,
                                               const DepthRegionParams& p) {
  PB_ASSIGN_OR_RETURN(DepthRegions regions, DepthSearchRegions(frame, background, p));
  return regions.boxes;
}

std::optional<double> NearestDepth(const DepthImage& depth, double x, double y, int window_px) {
  const int u = int(std::lround(x)), v = int(std::lround(y));
  double best = 0;
  for (int dv = -window_px; dv <= window_px; ++dv) {
    for (int du = -window_px; du <= window_px; ++du) {
      if (u + du < 0 || v + dv < 0 || u + du >= depth.width || v + dv >= depth.height) continue;
      const double z = depth.at(u + du, v + dv);
      if (z > 0 && std::isfinite(z) && (best == 0 || z < best)) best = z;
    }
  }
  if (best == 0) return std::nullopt;
  return best;
}

double InPlaneRotation(const Affine& H) { return std::atan2(H.c - H.b, H.a + H.d); }

std::optional<ViewDepth> MakeViewDepth(const DepthImage& depth, const std::optional<CameraIntrinsics>& intrinsics,
                                       const std::vector<Edgelet>& edgelets, int window_px) {
  if (!intrinsics || depth.data.empty() || depth.channels != 1) return std::nullopt;
  const CameraIntrinsics& k = *intrinsics;
  ViewDepth out;
  out.intrinsics = k;
  double n = 0;
  for (int v = 0; v < depth.height; ++v) {
    for (int u = 0; u < depth.width; ++u) {
      const double z = depth.at(u, v);
      if (!(z > 0) || !std::isfinite(z)) continue;
      out.centroid += Eigen::Vector3d((u - k.cx) * z / k.fx, (v - k.cy) * z / k.fy, z);
      ++n;
    }
  }
  if (n == 0) return std::nullopt;
  out.centroid /= n;
  for (const Edgelet& e : edgelets) out.edgelet_depth.push_back(NearestDepth(depth, e.x, e.y, window_px).value_or(0));
  return out;
}

namespace {

std::optional<double> Median(std::vector<double> values) {
  if (values.empty()) return std::nullopt;
  const size_t h = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + h, values.end());
  if (values.size() % 2 == 1) return values[h];
  const double upper = values[h];
  return 0.5 * (upper + *std::max_element(values.begin(), values.begin() + h));
}

}  // namespace

std::optional<Pose> PoseFromMatch(const ViewDepth& view, const Affine& H, const std::vector<int>& matched_view,
                                  const std::vector<Edgelet>& explained, const DepthImage& frame_depth,
                                  const CameraIntrinsics& frame_k, int window_px) {
  std::vector<double> scene, model;
  for (const Edgelet& e : explained) {
    if (auto z = NearestDepth(frame_depth, e.x, e.y, window_px)) scene.push_back(*z);
  }
  for (int i : matched_view) {
    if (i >= 0 && size_t(i) < view.edgelet_depth.size() && view.edgelet_depth[size_t(i)] > 0) {
      model.push_back(view.edgelet_depth[size_t(i)]);
    }
  }
  const std::optional<double> z_scene = Median(scene), z_model = Median(model);
  if (!z_scene || !z_model) return std::nullopt;
  const Eigen::Vector3d& c = view.centroid;
  const CameraIntrinsics& vk = view.intrinsics;
  const Edgelet image_c = H.Map({vk.fx * c.x() / c.z() + vk.cx, vk.fy * c.y() / c.z() + vk.cy, 0});
  const double z = c.z() + (*z_scene - *z_model);
  const Eigen::Vector3d c_frame((image_c.x - frame_k.cx) * z / frame_k.fx, (image_c.y - frame_k.cy) * z / frame_k.fy, z);
  const Pose T = Eigen::Translation3d(c_frame) * Eigen::AngleAxisd(InPlaneRotation(H), Eigen::Vector3d::UnitZ()) *
                 Eigen::Translation3d(-c);
  return T;
}

}  // namespace perceptbench::p04
