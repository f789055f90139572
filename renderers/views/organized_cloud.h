// RenderedView -> organized PCL cloud in the camera frame (OpenCV convention: x right, y down,
// z forward, metres). PCL types are only forward-declared here; include <pcl/point_cloud.h> and
// <pcl/point_types.h> where the cloud is used (unproject.h has the PCL-free variant).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "renderers/renderer.h"

namespace pcl {
struct PointXYZ;
struct PointXYZRGB;
template <typename PointT>
class PointCloud;
}  // namespace pcl

namespace perceptbench {

/// Organized cloud (width x height of the depth image): point (u, v) = ((u - cx) z / fx,
/// (v - cy) z / fy, z) with the rendered colour (0, 0, 0 when the view has no rgb); NaN x/y/z where
/// depth is 0 or not finite. is_dense is true only when every pixel has a return. Sensor origin and
/// orientation are the identity (the cloud is in the camera frame). Reuses `cloud`'s storage.
void ToOrganizedCloud(const RenderedView& view, pcl::PointCloud<pcl::PointXYZRGB>* cloud);
pcl::PointCloud<pcl::PointXYZRGB> ToOrganizedCloud(const RenderedView& view);

/// Same without colour.
void ToOrganizedCloud(const RenderedView& view, pcl::PointCloud<pcl::PointXYZ>* cloud);

/// The points of ToOrganizedCloud that have a return, in the same row-major order, as an unorganized
/// cloud (width = point count, height 1, is_dense true). A 640x480 view of one object keeps a few
/// per cent of its 307,200 pixels, so a training set of hundreds of views fits in memory this way.
void ToFiniteCloud(const RenderedView& view, pcl::PointCloud<pcl::PointXYZRGB>* cloud);

/// An unorganized cloud of `points` (camera frame, metres, all finite), every point coloured grey
/// `grey`; is_dense true.
std::shared_ptr<pcl::PointCloud<pcl::PointXYZRGB>> PointsToCloud(const std::vector<Eigen::Vector3f>& points,
                                                                 uint8_t grey = 128);

}  // namespace perceptbench
