// p03_fpfh descriptor: pcl::FPFHEstimationOMP with one thread (the runner parallelises trials).
#include <pcl/features/fpfh_omp.h>
#include <pcl/search/kdtree.h>

#include <cmath>

#include "methods/p03_lidar_templates/local_descriptors.h"

namespace perceptbench {

Result<std::vector<std::vector<float>>> FpfhClassifier::DescribeRegions(const p03::OrientedRegions& regions,
                                                                        const std::string& sample_id,
                                                                        double support_m) const {
  auto keypoints = pcl::make_shared<p03::NormalCloud>();
  for (const int i : regions.keypoints) keypoints->push_back((*regions.subsampled)[i]);
  // Sec. V-B.3: spheres of radius support_m on the cloud subsampled to the region spacing; the
  // normals given must be those of the search surface.
  pcl::FPFHEstimationOMP<pcl::PointNormal, pcl::PointNormal, pcl::FPFHSignature33> estimator(1);
  estimator.setInputCloud(keypoints);
  estimator.setSearchSurface(regions.subsampled);
  estimator.setInputNormals(regions.subsampled);
  estimator.setSearchMethod(pcl::make_shared<pcl::search::KdTree<pcl::PointNormal>>());
  estimator.setRadiusSearch(support_m);
  pcl::PointCloud<pcl::FPFHSignature33> histograms;
  estimator.compute(histograms);
  std::vector<std::vector<float>> out;
  for (const auto& h : histograms) {
    std::vector<float> v(h.histogram, h.histogram + 33);
    bool finite = true;
    for (float x : v) finite = finite && std::isfinite(x);
    if (finite) out.push_back(std::move(v));
  }
  if (out.empty()) {
    return InvalidInput(std::string(kName) + ": sample \"" + sample_id + "\": empty_input: no finite FPFH");
  }
  return out;
}

}  // namespace perceptbench
