#include "methods/p05_manhattan/normal_baselines.h"

#include <pcl/features/normal_3d.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <exception>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/rgbd.hpp>
#include <string>

#include "methods/api/serial_kdtree.h"
#include "methods/p05_manhattan/normals.h"

namespace perceptbench::p05 {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

Status CheckInput(const DepthImage& depth, const CameraIntrinsics& k, const char* who) {
  if (depth.empty() || depth.channels != 1) return InvalidInput(std::string(who) + ": empty or multi-channel depth image");
  if (k.width != depth.width || k.height != depth.height) {
    return InvalidInput(std::string(who) + ": intrinsics are " + std::to_string(k.width) + "x" + std::to_string(k.height) +
                        ", the depth image " + std::to_string(depth.width) + "x" + std::to_string(depth.height));
  }
  return Status::Ok();
}

/// `n` unit and facing the camera at `p` (the camera at the origin), or NaN when not finite / zero.
Eigen::Vector3f TowardsCamera(Eigen::Vector3f n, const Eigen::Vector3f& p) {
  if (!n.allFinite() || n.norm() < 0.5f) return Eigen::Vector3f::Constant(kNaN);
  n.normalize();
  return n.dot(p) > 0.0f ? Eigen::Vector3f(-n) : n;
}

}  // namespace

Result<OrientedGrid> EstimateKdTreeNormals(const DepthImage& depth, const CameraIntrinsics& k, double radius_m,
                                           StageTimes* times) {
  PB_RETURN_IF_ERROR(CheckInput(depth, k, "p05 kd-tree normals"));
  if (!(radius_m > 0.0)) return InvalidInput("p05 kd-tree normals: radius_m must be > 0");
  OrientedGrid grid = DepthPointGrid(depth, k);
  ScopedStageTimer timer(times, "normals");
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  std::vector<size_t> pixel_of;
  for (size_t i = 0; i < grid.size(); ++i) {
    if (!grid.points[i].allFinite()) continue;
    pcl::PointXYZ p;
    p.getVector3fMap() = grid.points[i];
    cloud->push_back(p);
    pixel_of.push_back(i);
  }
  if (cloud->empty()) return grid;
  pcl::PointCloud<pcl::Normal> normals;
  try {
    pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> estimation;
    estimation.setInputCloud(cloud);
    estimation.setSearchMethod(std::make_shared<SerialKdTree<pcl::PointXYZ>>(/*sorted=*/false));
    estimation.setRadiusSearch(radius_m);
    estimation.setViewPoint(0.0f, 0.0f, 0.0f);
    estimation.compute(normals);
  } catch (const std::exception& e) {
    return InternalError(std::string("p05 kd-tree normals: PCL threw: ") + e.what());
  }
  if (normals.size() != cloud->size()) return InternalError("p05 kd-tree normals: PCL returned a normal count unlike the points'");
  for (size_t j = 0; j < normals.size(); ++j) {
    const size_t i = pixel_of[j];
    grid.normals[i] = TowardsCamera(normals[j].getNormalVector3fMap(), grid.points[i]);
  }
  return grid;
}

Result<OrientedGrid> EstimateFalsNormals(const DepthImage& depth, const CameraIntrinsics& k, int window_px,
                                         StageTimes* times) {
  PB_RETURN_IF_ERROR(CheckInput(depth, k, "p05 FALS normals"));
  if (window_px != 1 && window_px != 3 && window_px != 5 && window_px != 7) {
    return InvalidInput("p05 FALS normals: window_px must be 1, 3, 5 or 7 (got " + std::to_string(window_px) + ")");
  }
  OrientedGrid grid = DepthPointGrid(depth, k);
  ScopedStageTimer timer(times, "normals");
  // RgbdNormals reads organized points: NaN where there is no return.
  cv::Mat points(depth.height, depth.width, CV_32FC3);
  for (int v = 0; v < depth.height; ++v) {
    for (int u = 0; u < depth.width; ++u) {
      const Eigen::Vector3f& p = grid.points[size_t(v) * depth.width + u];
      points.at<cv::Vec3f>(v, u) = cv::Vec3f(p.x(), p.y(), p.z());
    }
  }
  const cv::Matx33f K(float(k.fx), 0.f, float(k.cx), 0.f, float(k.fy), float(k.cy), 0.f, 0.f, 1.f);
  cv::Mat normals;
  try {
    cv::rgbd::RgbdNormals fals(depth.height, depth.width, CV_32F, K, window_px,
                               cv::rgbd::RgbdNormals::RGBD_NORMALS_METHOD_FALS);
    fals(points, normals);
  } catch (const std::exception& e) {
    return InternalError(std::string("p05 FALS normals: OpenCV threw: ") + e.what());
  }
  // RgbdNormals does not leave missing points out of its window (its documentation says nothing of
  // them; beside a hole it returns normals 85-95 deg off): every normal whose window_px x window_px
  // window holds a pixel without a return is left out, as the integral image and the kd-tree give
  // none from points they do not have.
  cv::Mat missing(depth.height, depth.width, CV_8U);
  for (int v = 0; v < depth.height; ++v) {
    for (int u = 0; u < depth.width; ++u) {
      missing.at<uint8_t>(v, u) = grid.points[size_t(v) * depth.width + u].allFinite() ? 0 : 255;
    }
  }
  cv::Mat near_missing;
  cv::dilate(missing, near_missing, cv::Mat::ones(window_px, window_px, CV_8U));
  for (int v = 0; v < depth.height; ++v) {
    for (int u = 0; u < depth.width; ++u) {
      const size_t i = size_t(v) * depth.width + u;
      if (!grid.points[i].allFinite() || near_missing.at<uint8_t>(v, u) != 0) continue;
      const cv::Vec3f n = normals.at<cv::Vec3f>(v, u);
      grid.normals[i] = TowardsCamera(Eigen::Vector3f(n[0], n[1], n[2]), grid.points[i]);
    }
  }
  return grid;
}

}  // namespace perceptbench::p05
