#include "methods/p10_rgbd_mcl/plane_extraction.h"

#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <cstdint>
#include <unordered_map>

#include "datasets/core/param_checks.h"

namespace perceptbench::p10 {
namespace {

using VoxelKey = std::tuple<int, int, int>;

struct Voxel {
  VoxelKey key;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  std::vector<size_t> points;  // indices into the full-resolution cloud
};

struct Cloud {
  std::vector<Eigen::Vector3d> xyz;
  std::vector<Eigen::Vector3f> rgb;
};

// ExtractPlanes' large buffers (contents meaningless between calls).
struct Scratch {
  Cloud cloud;
  std::vector<size_t> voxel_of, support;
  std::vector<Eigen::Vector3d> pts;
};

// Fills `c` (cleared first; its capacity is kept).
void BackProject(const DepthImage& depth, const RgbImage& rgb, const CameraIntrinsics& k,
                 const PlaneExtractionParams& p, Cloud* out) {
  Cloud& c = *out;
  c.xyz.clear();
  c.rgb.clear();
  const size_t pixels = size_t((depth.width + p.pixel_stride - 1) / p.pixel_stride) *
                        size_t((depth.height + p.pixel_stride - 1) / p.pixel_stride);
  c.xyz.reserve(pixels);
  const bool colour = !rgb.empty() && rgb.width == depth.width && rgb.height == depth.height && rgb.channels >= 3;
  for (int v = 0; v < depth.height; v += p.pixel_stride) {
    for (int u = 0; u < depth.width; u += p.pixel_stride) {
      const float z = depth.at(u, v);
      if (!(z > 0) || !std::isfinite(z) || z > p.max_depth_m) continue;
      c.xyz.push_back(k.Unproject(u, v, z));
      if (colour) {
        if (c.rgb.capacity() < pixels) c.rgb.reserve(pixels);
        c.rgb.emplace_back(rgb.at(u, v, 0) / 255.f, rgb.at(u, v, 1) / 255.f, rgb.at(u, v, 2) / 255.f);
      }
    }
  }
}

// Voxels in key order (deterministic), each with its centroid and its points (ascending).
// `voxel_of`: scratch (resized to the cloud).
std::vector<Voxel> Voxelise(const Cloud& c, double leaf, std::vector<size_t>* voxel_of_scratch) {
  std::unordered_map<uint64_t, size_t> index;  // 21 bits per coordinate (+-1e6 voxels)
  std::vector<Voxel> voxels;
  std::vector<size_t>& voxel_of = *voxel_of_scratch;
  voxel_of.resize(c.xyz.size());
  std::vector<size_t> count;
  uint64_t last = ~uint64_t(0);  // neighbouring pixels mostly share a voxel: skip the lookup then
  size_t last_voxel = 0;
  for (size_t i = 0; i < c.xyz.size(); ++i) {
    const Eigen::Vector3d& p = c.xyz[i];
    const VoxelKey key{int(std::floor(p.x() / leaf)), int(std::floor(p.y() / leaf)), int(std::floor(p.z() / leaf))};
    const uint64_t packed = (uint64_t(std::get<0>(key) + (1 << 20)) << 42) |
                            (uint64_t(std::get<1>(key) + (1 << 20)) << 21) | uint64_t(std::get<2>(key) + (1 << 20));
    if (packed != last) {
      auto [it, fresh] = index.emplace(packed, voxels.size());
      if (fresh) voxels.push_back({key, Eigen::Vector3d::Zero(), {}}), count.push_back(0);
      last = packed, last_voxel = it->second;
    }
    voxel_of[i] = last_voxel;
    ++count[last_voxel];
  }
  for (size_t v = 0; v < voxels.size(); ++v) voxels[v].points.reserve(count[v]);
  for (size_t i = 0; i < c.xyz.size(); ++i) voxels[voxel_of[i]].points.push_back(i);
  std::sort(voxels.begin(), voxels.end(), [](const Voxel& a, const Voxel& b) { return a.key < b.key; });
  for (Voxel& v : voxels) {
    for (size_t i : v.points) v.centroid += c.xyz[i];
    v.centroid /= double(v.points.size());
  }
  return voxels;
}

// Indices (into `ids`) of the largest 26-connected component of the voxels ids[...].
std::vector<size_t> LargestComponent(const std::vector<Voxel>& voxels, const std::vector<size_t>& ids) {
  std::map<VoxelKey, size_t> where;
  for (size_t k = 0; k < ids.size(); ++k) where[voxels[ids[k]].key] = k;
  std::vector<int> label(ids.size(), -1);
  std::vector<size_t> best;
  for (size_t seed = 0; seed < ids.size(); ++seed) {
    if (label[seed] >= 0) continue;
    std::vector<size_t> comp{seed}, stack{seed};
    label[seed] = int(seed);
    while (!stack.empty()) {
      const size_t k = stack.back();
      stack.pop_back();
      const auto [x, y, z] = voxels[ids[k]].key;
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dz = -1; dz <= 1; ++dz) {
            auto it = where.find({x + dx, y + dy, z + dz});
            if (it == where.end() || label[it->second] >= 0) continue;
            label[it->second] = int(seed);
            comp.push_back(it->second);
            stack.push_back(it->second);
          }
    }
    if (comp.size() > best.size()) best = std::move(comp);
  }
  std::sort(best.begin(), best.end());
  return best;
}

// RANSAC plane over the remaining voxels' centroids: inlier positions in `remaining`, plane (n, d).
bool RansacPlane(const std::vector<Voxel>& voxels, const std::vector<size_t>& remaining, const PlaneExtractionParams& p,
                 std::vector<size_t>* inliers, Eigen::Vector3d* n, double* d) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  for (size_t id : remaining) {
    const Eigen::Vector3d& c = voxels[id].centroid;
    cloud->push_back(pcl::PointXYZ(float(c.x()), float(c.y()), float(c.z())));
  }
  cloud->is_dense = true;
  pcl::SACSegmentation<pcl::PointXYZ> sac;  // PCL seeds its RNG with a constant: deterministic
  sac.setOptimizeCoefficients(true);
  sac.setModelType(pcl::SACMODEL_PLANE);
  sac.setMethodType(pcl::SAC_RANSAC);
  sac.setDistanceThreshold(p.ransac_threshold_m);
  sac.setMaxIterations(p.ransac_iterations);
  sac.setInputCloud(cloud);
  pcl::ModelCoefficients coefficients;
  pcl::PointIndices found;
  sac.segment(found, coefficients);
  if (found.indices.size() < 3 || coefficients.values.size() != 4) return false;
  const Eigen::Vector3d raw(coefficients.values[0], coefficients.values[1], coefficients.values[2]);
  if (!(raw.norm() > 0)) return false;
  *n = raw.normalized();
  *d = -coefficients.values[3] / raw.norm();
  inliers->assign(found.indices.begin(), found.indices.end());
  return true;
}

Eigen::Vector3f MedianColour(const Cloud& c, const std::vector<size_t>& points) {
  if (c.rgb.empty() || points.empty()) return Eigen::Vector3f::Zero();
  Eigen::Vector3f out;
  std::vector<float> channel(points.size());
  for (int ch = 0; ch < 3; ++ch) {
    for (size_t i = 0; i < points.size(); ++i) channel[i] = c.rgb[points[i]][ch];
    std::nth_element(channel.begin(), channel.begin() + channel.size() / 2, channel.end());
    out[ch] = channel[channel.size() / 2];
  }
  return out;
}

}  // namespace

Status PlaneExtractionParams::Validate() const {
  PB_RETURN_IF_ERROR(params::RequireGreater("max_depth_m", max_depth_m, 0.0));
  PB_RETURN_IF_ERROR(params::RequireGreater("voxel_m", voxel_m, 0.0));
  PB_RETURN_IF_ERROR(params::RequireGreater("ransac_threshold_m", ransac_threshold_m, 0.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("ransac_iterations", ransac_iterations, 1, 1000000));
  PB_RETURN_IF_ERROR(params::RequireAtLeast("min_area_m2", min_area_m2, 0.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("min_remaining_fraction", min_remaining_fraction, 0.0, 1.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("max_iterations", max_iterations, 1, 1000));
  PB_RETURN_IF_ERROR(params::RequireInRange("pixel_stride", pixel_stride, 1, 64));
  PB_RETURN_IF_ERROR(params::RequireInRange("max_support", max_support, 1, 1000000));
  return Status::Ok();
}

Result<PlaneExtraction> ExtractPlanes(const DepthImage& depth, const RgbImage& rgb, const CameraIntrinsics& k,
                                      const PlaneExtractionParams& p) {
  PB_RETURN_IF_ERROR(p.Validate());
  if (depth.width != k.width || depth.height != k.height || depth.channels != 1) {
    return InvalidInput("ExtractPlanes: the depth image's size differs from the intrinsics'");
  }
  // Per-thread buffers reused across frames: a 640 x 480 frame's cloud and point lists are several MB,
  // which malloc maps and unmaps afresh each frame (page faults) when they are per call.
  thread_local Scratch scratch;
  BackProject(depth, rgb, k, p, &scratch.cloud);
  const Cloud& cloud = scratch.cloud;
  const std::vector<Voxel> voxels = Voxelise(cloud, p.voxel_m, &scratch.voxel_of);
  PlaneExtraction out;
  out.voxels = voxels.size();
  std::vector<size_t> remaining(voxels.size());
  for (size_t i = 0; i < remaining.size(); ++i) remaining[i] = i;
  double last_area = std::numeric_limits<double>::infinity();
  while (out.iterations < p.max_iterations && remaining.size() >= 3) {
    const bool enough = double(remaining.size()) >= p.min_remaining_fraction * double(voxels.size());
    const bool big = last_area > p.min_area_m2;
    if (p.stop_rule == StopRule::kPrintedOr ? !(enough || big) : !(enough && big)) break;
    ++out.iterations;
    std::vector<size_t> inliers;
    Eigen::Vector3d n;
    double d = 0.0;
    if (!RansacPlane(voxels, remaining, p, &inliers, &n, &d)) break;
    std::vector<size_t> ids;
    for (size_t i : inliers) ids.push_back(remaining[i]);
    const std::vector<size_t> part = LargestComponent(voxels, ids);
    std::vector<size_t>& support = scratch.support;  // full-resolution points of the part near the plane
    support.clear();
    std::vector<bool> taken(voxels.size(), false);
    size_t candidates = 0;
    for (size_t k2 : part) candidates += voxels[ids[k2]].points.size();
    support.reserve(candidates);
    for (size_t k2 : part) {
      taken[ids[k2]] = true;
      for (size_t i : voxels[ids[k2]].points) {
        if (std::abs(n.dot(cloud.xyz[i]) - d) <= p.ransac_threshold_m) support.push_back(i);
      }
    }
    remaining.erase(std::remove_if(remaining.begin(), remaining.end(), [&](size_t id) { return taken[id]; }),
                    remaining.end());
    last_area = 0.0;
    if (support.size() < 3) continue;
    std::vector<Eigen::Vector3d>& pts = scratch.pts;
    pts.clear();
    pts.reserve(support.size());
    for (size_t i : support) pts.push_back(cloud.xyz[i]);
    Eigen::Vector3d fn, centroid;
    double fd = 0.0;
    FitPlane(pts, {}, &fn, &fd, &centroid);
    if (fd < 0) fn = -fn, fd = -fd;  // normal towards the camera at the origin: n . 0 - d < 0 -> flip
    PlanarPolygon poly = PolygonOnPlane(pts, -fn, -fd, size_t(p.max_support));
    last_area = poly.area_m2;
    if (poly.area_m2 <= p.min_area_m2) continue;
    poly.colour = MedianColour(cloud, support);
    out.planes.push_back(std::move(poly));
  }
  return out;
}

PlanarPolygon TransformPolygon(const PlanarPolygon& poly, const Pose& T) {
  PlanarPolygon out = poly;
  out.normal = T.linear() * poly.normal;
  out.centroid = T * poly.centroid;
  out.offset = out.normal.dot(out.centroid);
  for (Eigen::Vector3d& h : out.hull) h = T * h;
  for (Eigen::Vector3d& s : out.support) s = T * s;
  return out;
}

}  // namespace perceptbench::p10
