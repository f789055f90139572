// p03_spin_images descriptor: pcl::SpinImageEstimation (header-only impl included here, the only TU).
#include <pcl/features/spin_image.h>
#include <pcl/features/impl/spin_image.hpp>
#include <pcl/search/kdtree.h>

#include <cmath>

#include "methods/p03_lidar_templates/local_descriptors.h"

namespace perceptbench {
namespace {
constexpr int kW = kP03SpinImageWidth;
// PCL's image: (kW + 1) alpha rows x (2 kW + 1) beta columns, beta in [-kW, kW] bins.
using PclSpinImage = pcl::Histogram<(kW + 1) * (2 * kW + 1)>;
}  // namespace

Result<std::vector<std::vector<float>>> SpinImagesClassifier::DescribeRegions(const p03::OrientedRegions& regions,
                                                                              const std::string& sample_id,
                                                                              double support_m) const {
  auto keypoints = pcl::make_shared<p03::NormalCloud>();
  for (const int i : regions.keypoints) keypoints->push_back((*regions.subsampled)[i]);
  // PCL's rectangular spin image has bin = radius / (kW sqrt 2), alpha in [0, kW bins), beta in
  // [-kW, kW) bins. bin = support / kW gives alpha over [0, support]; the beta columns outside
  // [-support/2, support/2] are cropped below (Johnson-Hebert's square image).
  pcl::SpinImageEstimation<pcl::PointNormal, pcl::PointNormal, PclSpinImage> estimator(kW, 0.0, 0);
  estimator.setInputCloud(keypoints);
  estimator.setInputNormals(keypoints);  // rotation axes = the keypoints' normals
  estimator.setSearchSurface(regions.surface);
  estimator.setSearchMethod(pcl::make_shared<pcl::search::KdTree<pcl::PointNormal>>());
  estimator.setRadiusSearch(support_m * std::sqrt(2.0));
  pcl::PointCloud<PclSpinImage> images;
  estimator.compute(images);
  std::vector<std::vector<float>> out;
  const int cols = 2 * kW + 1;
  for (const auto& image : images) {
    std::vector<float> v;
    v.reserve(kP03SpinImageValues);
    bool finite = true;
    for (int a = 0; a <= kW; ++a) {
      for (int b = kW - kW / 2; b <= kW + kW / 2; ++b) {
        const float x = image.histogram[a * cols + b];
        finite = finite && std::isfinite(x);
        v.push_back(x);
      }
    }
    if (finite) out.push_back(std::move(v));
  }
  if (out.empty()) {
    return InvalidInput(std::string(kName) + ": sample \"" + sample_id + "\": empty_input: no finite spin image");
  }
  return out;
}

}  // namespace perceptbench
