// Synthetic objects of paper p15 Sec. VI-B (Fig. 2, Fig. 4): 7 shapes (cylinder, cube, cone, plane,
// sphere, torus, die) x 7 uniform colours = 49 objects, given as whole-shape point clouds sampled
// uniformly from the analytic surface (not rendered views: "not partial but the whole shape of each
// object was given").
//
// The paper gives neither sizes nor colours; ours (documented per shape in the .cpp, household-object
// sizes of 7-20 cm so that each spans several 1 cm voxels) are stand-ins. The die is the cube with
// rounded edges and corners (1 cm radius) in the same uniform colour: the paper's Fig. 3 shows that a
// rotation-invariant colour descriptor cannot tell the die from the cube of the same colour, so the
// two differ only in geometry; pips are omitted (a few-mm dimple is below the 1 cm voxel size).
//
// Frame: model frame, metres, the shape's bounding-box centre at the origin, z up.
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "datasets/core/status.h"

namespace perceptbench::experiments::p15 {

/// The 7 shape names in the paper's order (Fig. 2): cylinder cube cone plane sphere torus die.
std::vector<std::string> SyntheticShapes();

struct SyntheticColour {
  std::string name;
  std::array<uint8_t, 3> rgb;  // 8-bit sRGB, as a Kinect / PCL PointXYZRGB stores it
};
/// The 7 colour names and values: red orange yellow green cyan blue purple.
std::vector<SyntheticColour> SyntheticColours();

/// `n` points drawn uniformly (by area) on the surface of `shape`, from Rng(seed). InvalidInput for an
/// unknown shape (listing the valid ones) or n < 1.
Result<std::vector<Eigen::Vector3f>> SampleShapeSurface(const std::string& shape, int n, uint64_t seed);

/// The unorganized cloud of `points` in one colour, each moved `z_offset_m` along +z (e.g. in front of
/// the sensor: camera frame, z forward).
pcl::PointCloud<pcl::PointXYZRGB>::Ptr ColouredCloud(const std::vector<Eigen::Vector3f>& points,
                                                     const std::array<uint8_t, 3>& rgb, float z_offset_m);

/// A rotation drawn uniformly from SO(3) (Shoemake's uniform unit quaternion), from Rng(seed).
Eigen::Matrix3f UniformRotation(uint64_t seed);

}  // namespace perceptbench::experiments::p15
