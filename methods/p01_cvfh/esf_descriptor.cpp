// pcl::ESFEstimation with a deterministic random source. PCL 1.13's computeESF calls
// srand(time(nullptr)) and rand() unqualified from inside namespace pcl; declaring pcl::srand /
// pcl::rand before including the implementation makes THIS translation unit's instantiation of
// ESFEstimation<PointXYZ, ESFSignature640> draw from a per-thread generator we seed, instead of the
// process-wide, time-seeded libc one (which made the descriptor change every second and race
// between threads). PCL's header has no extern template, so our instantiation is the one this
// program links. Only this TU sees the two functions.
#include <pcl/features/esf.h>

#include <cstdint>
#include <random>

namespace perceptbench::p01::esf_random {
thread_local uint32_t seed = 1;
thread_local std::minstd_rand engine(1);
}  // namespace perceptbench::p01::esf_random

namespace pcl {
/// Replaces ::srand for ESFEstimation: resets the per-thread generator to the seed set by ComputeEsf
/// (the time-based argument is ignored).
inline void srand(unsigned int) { perceptbench::p01::esf_random::engine.seed(perceptbench::p01::esf_random::seed); }
/// Replaces ::rand for ESFEstimation: values in [0, 2^31 - 2].
inline int rand() { return static_cast<int>(perceptbench::p01::esf_random::engine() - 1); }
}  // namespace pcl

#include <pcl/features/impl/esf.hpp>

#include <cmath>
#include <exception>

#include "methods/p01_cvfh/pcl_descriptors.h"

namespace perceptbench::p01 {

Result<std::vector<DescriptorRegion>> ComputeEsf(const pcl::PointCloud<pcl::PointNormal>& cloud, uint32_t seed) {
  if (cloud.size() < 3) return InvalidInput("ESF: " + std::to_string(cloud.size()) + " points, need >= 3");
  try {
    auto xyz = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    xyz->resize(cloud.size());
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    for (size_t i = 0; i < cloud.size(); ++i) {
      (*xyz)[i].getVector3fMap() = cloud[i].getVector3fMap();
      c += cloud[i].getVector3fMap().cast<double>();
      n += cloud[i].getNormalVector3fMap().cast<double>();
    }
    esf_random::seed = seed == 0 ? 1u : seed;  // minstd_rand needs a non-zero state
    pcl::ESFEstimation<pcl::PointXYZ, pcl::ESFSignature640> esf;
    esf.setInputCloud(xyz);
    pcl::PointCloud<pcl::ESFSignature640> signature;
    esf.compute(signature);
    if (signature.size() != 1) return InternalError("ESFEstimation returned " + std::to_string(signature.size()) + " signatures");
    DescriptorRegion r;
    r.centroid = (c / double(cloud.size())).cast<float>();
    r.normal = n.norm() > 0 ? Eigen::Vector3f(n.normalized().cast<float>()) : Eigen::Vector3f::UnitZ();
    r.num_points = static_cast<int>(cloud.size());
    r.histogram.assign(signature[0].histogram, signature[0].histogram + 640);
    for (size_t i = 0; i < r.histogram.size(); ++i) {
      if (!std::isfinite(r.histogram[i])) return InternalError("ESFEstimation produced a non-finite bin " + std::to_string(i));
    }
    return std::vector<DescriptorRegion>{std::move(r)};
  } catch (const std::exception& e) {
    return InternalError(std::string("ESFEstimation threw: ") + e.what());
  }
}

}  // namespace perceptbench::p01
