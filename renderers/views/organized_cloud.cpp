#include "renderers/views/organized_cloud.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <limits>
#include <vector>

namespace perceptbench {
namespace {

template <typename PointT, typename SetColor>
void Fill(const RenderedView& view, pcl::PointCloud<PointT>* cloud, SetColor set_color) {
  PB_CHECK(cloud != nullptr);
  const DepthImage& d = view.depth;
  const CameraIntrinsics& k = view.intrinsics;
  PB_CHECK(d.channels == 1 && d.data.size() == size_t(d.width) * d.height) << "ToOrganizedCloud: malformed depth";
  cloud->resize(size_t(d.width) * d.height);
  cloud->width = d.width;
  cloud->height = d.height;
  cloud->sensor_origin_.setZero();
  cloud->sensor_orientation_.setIdentity();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<float> xs(d.width);
  for (int u = 0; u < d.width; ++u) xs[u] = static_cast<float>((u - k.cx) / k.fx);
  bool dense = true;
  for (int v = 0; v < d.height; ++v) {
    const float y = static_cast<float>((v - k.cy) / k.fy);
    const size_t row = size_t(v) * d.width;
    for (int u = 0; u < d.width; ++u) {
      const float z = d.data[row + u];
      PointT& p = (*cloud)[row + u];
      if (z > 0.0f && std::isfinite(z)) {
        p.x = xs[u] * z;
        p.y = y * z;
        p.z = z;
      } else {
        p.x = p.y = p.z = nan;
        dense = false;
      }
      set_color(p, row + u);
    }
  }
  cloud->is_dense = dense;
}

}  // namespace

void ToOrganizedCloud(const RenderedView& view, pcl::PointCloud<pcl::PointXYZRGB>* cloud) {
  const bool has_rgb = view.rgb.channels == 3 && view.rgb.width == view.depth.width &&
                       view.rgb.height == view.depth.height && !view.rgb.empty();
  const uint8_t* rgb = has_rgb ? view.rgb.data.data() : nullptr;
  Fill(view, cloud, [rgb](pcl::PointXYZRGB& p, size_t i) {
    if (rgb != nullptr) {
      p.r = rgb[3 * i];
      p.g = rgb[3 * i + 1];
      p.b = rgb[3 * i + 2];
    } else {
      p.r = p.g = p.b = 0;
    }
    p.a = 255;
  });
}

pcl::PointCloud<pcl::PointXYZRGB> ToOrganizedCloud(const RenderedView& view) {
  pcl::PointCloud<pcl::PointXYZRGB> cloud;
  ToOrganizedCloud(view, &cloud);
  return cloud;
}

void ToOrganizedCloud(const RenderedView& view, pcl::PointCloud<pcl::PointXYZ>* cloud) {
  Fill(view, cloud, [](pcl::PointXYZ&, size_t) {});
}

void ToFiniteCloud(const RenderedView& view, pcl::PointCloud<pcl::PointXYZRGB>* cloud) {
  PB_CHECK(cloud != nullptr);
  const DepthImage& d = view.depth;
  const CameraIntrinsics& k = view.intrinsics;
  PB_CHECK(d.channels == 1 && d.data.size() == size_t(d.width) * d.height) << "ToFiniteCloud: malformed depth";
  const bool has_rgb = view.rgb.channels == 3 && view.rgb.width == d.width && view.rgb.height == d.height &&
                       !view.rgb.empty();
  size_t finite = 0;
  for (float z : d.data) finite += (z > 0.0f && std::isfinite(z)) ? 1 : 0;
  cloud->clear();
  cloud->reserve(finite);
  for (int v = 0; v < d.height; ++v) {
    // The same float expressions as Fill, so each point equals its organized twin bit for bit.
    const float y = static_cast<float>((v - k.cy) / k.fy);
    const size_t row = size_t(v) * d.width;
    for (int u = 0; u < d.width; ++u) {
      const float z = d.data[row + u];
      if (!(z > 0.0f && std::isfinite(z))) continue;
      pcl::PointXYZRGB p;
      p.x = static_cast<float>((u - k.cx) / k.fx) * z;
      p.y = y * z;
      p.z = z;
      const uint8_t* c = has_rgb ? &view.rgb.data[3 * (row + u)] : nullptr;
      p.r = c ? c[0] : 0;
      p.g = c ? c[1] : 0;
      p.b = c ? c[2] : 0;
      p.a = 255;
      cloud->push_back(p);
    }
  }
  cloud->width = static_cast<uint32_t>(cloud->size());
  cloud->height = 1;
  cloud->is_dense = true;
  cloud->sensor_origin_.setZero();
  cloud->sensor_orientation_.setIdentity();
}

std::shared_ptr<pcl::PointCloud<pcl::PointXYZRGB>> PointsToCloud(const std::vector<Eigen::Vector3f>& points,
                                                                 uint8_t grey) {
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZRGB>>();
  for (const auto& q : points) {
    pcl::PointXYZRGB pt;
    pt.x = q.x();
    pt.y = q.y();
    pt.z = q.z();
    pt.r = pt.g = pt.b = grey;
    cloud->push_back(pt);
  }
  cloud->is_dense = true;
  return cloud;
}

}  // namespace perceptbench
