// VFHEstimation and OURCVFHEstimation through PCL's precompiled instantiations (no impl/*.hpp).
// ESF lives in esf_descriptor.cpp (it needs its own instantiation).
#include "methods/p01_cvfh/pcl_descriptors.h"

#include <pcl/features/our_cvfh.h>
#include <pcl/features/vfh.h>
#include <pcl/search/kdtree.h>

#include <cmath>
#include <exception>

namespace perceptbench::p01 {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Centroid and normalised mean normal of all points.
void WholeView(const pcl::PointCloud<pcl::PointNormal>& cloud, DescriptorRegion* r) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  for (const auto& p : cloud) {
    c += p.getVector3fMap().cast<double>();
    n += p.getNormalVector3fMap().cast<double>();
  }
  r->centroid = (c / double(cloud.size())).cast<float>();
  r->normal = n.norm() > 0 ? Eigen::Vector3f(n.normalized().cast<float>()) : Eigen::Vector3f::UnitZ();
  r->num_points = static_cast<int>(cloud.size());
}

Status CheckHistogram(const std::vector<float>& h, const char* what) {
  for (size_t i = 0; i < h.size(); ++i) {
    if (!std::isfinite(h[i])) return InternalError(std::string(what) + " produced a non-finite bin " + std::to_string(i));
  }
  return Status::Ok();
}

}  // namespace

Result<std::vector<DescriptorRegion>> ComputeVfh263(const pcl::PointCloud<pcl::PointNormal>& cloud,
                                                    bool normalize_bins) {
  if (cloud.size() < 2) return InvalidInput("VFH: " + std::to_string(cloud.size()) + " points, need >= 2");
  try {
    auto input = pcl::make_shared<pcl::PointCloud<pcl::PointNormal>>(cloud);
    pcl::VFHEstimation<pcl::PointNormal, pcl::PointNormal, pcl::VFHSignature308> vfh;
    vfh.setInputCloud(input);
    vfh.setInputNormals(input);
    vfh.setSearchMethod(pcl::make_shared<pcl::search::KdTree<pcl::PointNormal>>());
    vfh.setViewPoint(0.0f, 0.0f, 0.0f);
    vfh.setNormalizeBins(normalize_bins);
    vfh.setFillSizeComponent(false);
    pcl::PointCloud<pcl::VFHSignature308> signature;
    vfh.compute(signature);
    if (signature.size() != 1) return InternalError("VFHEstimation returned " + std::to_string(signature.size()) + " signatures");
    DescriptorRegion r;
    WholeView(cloud, &r);
    r.histogram.reserve(kVfh263Bins);
    for (int i = 0; i < 308; ++i) {
      if (i >= 3 * kAngleBins && i < 4 * kAngleBins) continue;  // the empty shape-distribution block
      r.histogram.push_back(signature[0].histogram[i]);
    }
    PB_RETURN_IF_ERROR(CheckHistogram(r.histogram, "VFHEstimation"));
    return std::vector<DescriptorRegion>{std::move(r)};
  } catch (const std::exception& e) {
    return InternalError(std::string("VFHEstimation threw: ") + e.what());
  }
}

Result<std::vector<DescriptorRegion>> ComputeOurCvfh(const pcl::PointCloud<pcl::PointNormal>& cloud,
                                                     const CvfhOptions& options, double refine_clusters) {
  if (cloud.size() < 2) return InvalidInput("OUR-CVFH: " + std::to_string(cloud.size()) + " points, need >= 2");
  try {
    auto xyz = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    auto normals = pcl::make_shared<pcl::PointCloud<pcl::Normal>>();
    xyz->resize(cloud.size());
    normals->resize(cloud.size());
    for (size_t i = 0; i < cloud.size(); ++i) {
      (*xyz)[i].getVector3fMap() = cloud[i].getVector3fMap();
      (*normals)[i].getNormalVector3fMap() = cloud[i].getNormalVector3fMap();
      (*normals)[i].curvature = cloud[i].curvature;
    }
    pcl::OURCVFHEstimation<pcl::PointXYZ, pcl::Normal, pcl::VFHSignature308> our;
    our.setInputCloud(xyz);
    our.setInputNormals(normals);
    our.setSearchMethod(pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
    our.setViewPoint(0.0f, 0.0f, 0.0f);
    our.setCurvatureThreshold(static_cast<float>(options.curvature_threshold));
    our.setClusterTolerance(static_cast<float>(options.region_distance_m));
    our.setEPSAngleThreshold(static_cast<float>(options.region_angle_deg * kPi / 180.0));
    our.setMinPoints(static_cast<size_t>(options.min_region_points));
    our.setNormalizeBins(options.normalize_bins);
    our.setRadiusNormals(static_cast<float>(options.recompute_normal_radius_m));
    // PCL keeps a region's points with acos(n . mean) < eps x refine_clusters. Off (<= 0): a factor
    // with eps x factor > pi keeps all of them, so no region shrinks to the 1-2 equidistant points
    // whose SGURF weights sum to 0 (NaN frame -> negative bin index -> Eigen assertion abort).
    const double eps_rad = options.region_angle_deg * kPi / 180.0;
    our.setRefineClusters(static_cast<float>(refine_clusters > 0.0 ? refine_clusters : 1.01 * kPi / eps_rad + 1.0));
    pcl::PointCloud<pcl::VFHSignature308> signatures;
    our.compute(signatures);
    if (signatures.empty()) return InternalError("OURCVFHEstimation returned no signature");
    std::vector<Eigen::Vector3f, Eigen::aligned_allocator<Eigen::Vector3f>> centroids, region_normals;
    our.getCentroidClusters(centroids);
    our.getCentroidNormalClusters(region_normals);
    std::vector<short> axes;
    our.getClusterAxes(axes);
    // Signature k belongs to region r where the axes counts of regions before r sum to <= k.
    std::vector<int> region_of;
    for (size_t r = 0; r < axes.size(); ++r) {
      for (int a = 0; a < axes[r]; ++a) region_of.push_back(static_cast<int>(r));
    }
    std::vector<DescriptorRegion> out;
    DescriptorRegion whole;
    WholeView(cloud, &whole);
    for (size_t k = 0; k < signatures.size(); ++k) {
      DescriptorRegion r = whole;
      if (k < region_of.size() && static_cast<size_t>(region_of[k]) < centroids.size()) {
        r.centroid = centroids[region_of[k]];
        if (static_cast<size_t>(region_of[k]) < region_normals.size()) r.normal = region_normals[region_of[k]];
      } else if (centroids.size() == 1) {  // PCL's fallback: no stable region, one whole-view signature
        r.centroid = centroids.front();
      }
      r.histogram.assign(signatures[k].histogram, signatures[k].histogram + 308);
      PB_RETURN_IF_ERROR(CheckHistogram(r.histogram, "OURCVFHEstimation"));
      out.push_back(std::move(r));
    }
    return out;
  } catch (const std::exception& e) {
    return InternalError(std::string("OURCVFHEstimation threw: ") + e.what());
  }
}

}  // namespace perceptbench::p01
