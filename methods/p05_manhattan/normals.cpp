#include "methods/p05_manhattan/normals.h"

#include <pcl/features/integral_image_normal.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <exception>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/photo.hpp>
#include <string>
#include <vector>

#include "datasets/core/param_checks.h"

namespace perceptbench::p05 {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// 255 where depth is known (> 0), else 0.
cv::Mat KnownMask(const DepthImage& depth) {
  cv::Mat known(depth.height, depth.width, CV_8U);
  for (int v = 0; v < depth.height; ++v) {
    for (int u = 0; u < depth.width; ++u) known.at<uint8_t>(v, u) = depth.at(u, v) > 0.0f ? 255 : 0;
  }
  return known;
}

DepthImage Diffuse(const DepthImage& depth, int reach_px) {
  DepthImage current = depth;
  for (int pass = 0; pass < reach_px; ++pass) {
    DepthImage next = current;
    for (int v = 0; v < depth.height; ++v) {
      for (int u = 0; u < depth.width; ++u) {
        if (current.at(u, v) > 0.0f) continue;
        double sum = 0.0;
        int count = 0;
        for (int dv = -1; dv <= 1; ++dv) {
          for (int du = -1; du <= 1; ++du) {
            const int uu = u + du, vv = v + dv;
            if (uu < 0 || vv < 0 || uu >= depth.width || vv >= depth.height) continue;
            const float z = current.at(uu, vv);
            if (z > 0.0f) {
              sum += z;
              ++count;
            }
          }
        }
        if (count > 0) next.at(u, v) = static_cast<float>(sum / count);
      }
    }
    current = std::move(next);
  }
  return current;
}

DepthImage Inpaint(const DepthImage& depth, int reach_px) {
  // Every hole is inpainted (a hole pixel left out of the mask would count as known depth 0); only
  // the band within reach_px of known depth is kept.
  const cv::Mat known = KnownMask(depth);
  cv::Mat grown, band;
  cv::dilate(known, grown, cv::Mat::ones(2 * reach_px + 1, 2 * reach_px + 1, CV_8U));
  cv::bitwise_and(grown, ~known, band);
  // OpenCV 4.6's Telea on 32-bit float images returns values outside the known range (a 2 m plane
  // gets 3.5 m inside a hole); on 16-bit millimetres it is exact to the millimetre.
  const cv::Mat src(depth.height, depth.width, CV_32F, const_cast<float*>(depth.data.data()));
  cv::Mat src_mm, dst_mm;
  src.convertTo(src_mm, CV_16U, 1000.0);
  cv::inpaint(src_mm, ~known, dst_mm, reach_px, cv::INPAINT_TELEA);
  DepthImage filled = depth;
  for (int v = 0; v < depth.height; ++v) {
    for (int u = 0; u < depth.width; ++u) {
      if (band.at<uint8_t>(v, u) != 0) filled.at(u, v) = 0.001f * dst_mm.at<uint16_t>(v, u);
    }
  }
  return filled;
}

pcl::IntegralImageNormalEstimation<pcl::PointXYZ, pcl::Normal>::NormalEstimationMethod PclMethod(
    IntegralNormalMethod method) {
  using Ne = pcl::IntegralImageNormalEstimation<pcl::PointXYZ, pcl::Normal>;
  switch (method) {
    case IntegralNormalMethod::kCovarianceMatrix:
      return Ne::COVARIANCE_MATRIX;
    case IntegralNormalMethod::kAverage3dGradient:
      return Ne::AVERAGE_3D_GRADIENT;
    case IntegralNormalMethod::kAverageDepthChange:
      return Ne::AVERAGE_DEPTH_CHANGE;
    case IntegralNormalMethod::kSimple3dGradient:
      return Ne::SIMPLE_3D_GRADIENT;
  }
  return Ne::AVERAGE_3D_GRADIENT;
}

Eigen::Vector3f BackProject(const CameraIntrinsics& k, int u, int v, float z) {
  return Eigen::Vector3f(float((u - k.cx) * z / k.fx), float((v - k.cy) * z / k.fy), z);
}

}  // namespace

Status NormalParams::Validate() const {
  PB_RETURN_IF_ERROR(params::RequireInRange("window_px", window_px, 3.0, 200.0));
  PB_RETURN_IF_ERROR(params::RequireGreater("max_depth_change_factor", max_depth_change_factor, 0.0));
  return Status::Ok();
}

DepthImage FillDepthHoles(const DepthImage& depth, HoleFill fill, int reach_px) {
  if (fill == HoleFill::kNone || reach_px <= 0 || depth.empty()) return depth;
  if (fill == HoleFill::kDiffusion) return Diffuse(depth, reach_px);
  return Inpaint(depth, reach_px);
}

Result<OrientedGrid> EstimateIntegralNormals(const DepthImage& depth, const CameraIntrinsics& k,
                                             const NormalParams& params, StageTimes* times) {
  if (depth.empty() || depth.channels != 1) return InvalidInput("p05 normals: empty or multi-channel depth image");
  if (k.width != depth.width || k.height != depth.height) {
    return InvalidInput("p05 normals: intrinsics are " + std::to_string(k.width) + "x" + std::to_string(k.height) +
                        ", the depth image " + std::to_string(depth.width) + "x" + std::to_string(depth.height));
  }
  ScopedStageTimer fill_timer(times, "hole_fill");
  const DepthImage filled = FillDepthHoles(depth, params.hole_fill, static_cast<int>(params.window_px / 2.0));
  fill_timer.Stop();
  ScopedStageTimer normal_timer(times, "normals");
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>(depth.width, depth.height);
  for (int v = 0; v < depth.height; ++v) {
    for (int u = 0; u < depth.width; ++u) {
      const float z = filled.at(u, v);
      pcl::PointXYZ& p = cloud->at(u, v);
      if (z > 0.0f && std::isfinite(z)) {
        p.getVector3fMap() = BackProject(k, u, v, z);
      } else {
        p.x = p.y = p.z = kNaN;
      }
    }
  }
  cloud->is_dense = false;
  pcl::PointCloud<pcl::Normal> normals;
  try {
    using Ne = pcl::IntegralImageNormalEstimation<pcl::PointXYZ, pcl::Normal>;
    Ne ne;
    ne.setNormalEstimationMethod(PclMethod(params.method));
    ne.setNormalSmoothingSize(static_cast<float>(params.window_px));
    ne.setMaxDepthChangeFactor(static_cast<float>(params.max_depth_change_factor));
    ne.setDepthDependentSmoothing(params.depth_dependent_smoothing);
    ne.setBorderPolicy(params.border == NormalBorder::kMirror ? Ne::BORDER_POLICY_MIRROR : Ne::BORDER_POLICY_IGNORE);
    ne.setInputCloud(cloud);
    ne.compute(normals);
  } catch (const std::exception& e) {
    return InternalError(std::string("p05 normals: PCL threw: ") + e.what());
  }
  OrientedGrid grid = DepthPointGrid(depth, k);  // filled pixels stay out of the grid
  for (size_t i = 0; i < grid.size(); ++i) {
    if (!grid.points[i].allFinite()) continue;
    const Eigen::Vector3f n = normals[i].getNormalVector3fMap();
    if (std::isfinite(n.x()) && std::isfinite(n.y()) && std::isfinite(n.z()) && n.norm() > 0.5f) {
      grid.normals[i] = n.normalized();
    }
  }
  return grid;
}

OrientedGrid DepthPointGrid(const DepthImage& depth, const CameraIntrinsics& k) {
  OrientedGrid grid;
  grid.width = depth.width;
  grid.height = depth.height;
  const Eigen::Vector3f nan3(kNaN, kNaN, kNaN);
  grid.points.assign(grid.size(), nan3);
  grid.normals.assign(grid.size(), nan3);
  for (int v = 0; v < depth.height; ++v) {
    for (int u = 0; u < depth.width; ++u) {
      const float z = depth.at(u, v);
      if (z > 0.0f && std::isfinite(z)) grid.points[size_t(v) * depth.width + u] = BackProject(k, u, v, z);
    }
  }
  return grid;
}

}  // namespace perceptbench::p05
