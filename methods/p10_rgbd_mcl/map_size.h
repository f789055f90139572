// Map sizes and plane errors for p10's mapping experiment (issue 24 Experiments 2; paper Sec. II: the
// planar map of the Stata Center's 70,000 m^2 takes 2 MB): the bytes of a planar map in a stated
// encoding, an OctoMap of the same scans for comparison, and extracted planes matched to the
// building's true planes.
// Frames: world, z up, metres.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "methods/p10_rgbd_mcl/planes.h"

namespace perceptbench::p10 {

/// Bytes per polygon of the planar map's encoding: the unit normal and the offset (4 float32), the
/// colour (3 uint8) and the hull's vertex count (uint16), then the hull in the plane's own 2D basis
/// (PlaneBasis; 2 float32 per vertex). The paper gives no encoding; this is the least that restores
/// each polygon (float32: ~1e-7 relative, far below the 3 cm of Algorithm 1's RANSAC).
constexpr size_t kPolygonHeaderBytes = 4 * 4 + 3 + 2;
constexpr size_t kHullVertexBytes = 2 * 4;

/// The planar map's size in that encoding.
size_t PlanarMapBytes(const std::vector<PlanarPolygon>& polygons);

struct OctoMapSize {
  size_t bytes = 0;           // octomap::OcTree::writeBinary (pruned maximum-likelihood bit stream)
  size_t leaves = 0;          // leaves after pruning
  size_t occupied_leaves = 0;
};

/// An octomap::OcTree at `resolution_m` of world-frame scans, each inserted from its sensor origin
/// with beams cut at max_range_m (insertPointCloud). REQUIRES: one origin per scan; resolution > 0.
OctoMapSize OctoMapOfScans(const std::vector<std::vector<Eigen::Vector3f>>& scans_world,
                           const std::vector<Eigen::Vector3d>& origins_world, double resolution_m,
                           double max_range_m);

/// An extracted plane's match among the true planes: the one whose normal is within max_angle_deg
/// (either sign) and whose infinite plane is nearest the plane's centroid, if that is within
/// max_distance_m; -1 (clutter or a wrong plane) otherwise.
struct PlaneMatch {
  int truth = -1;
  double angle_deg = 0.0;   // between the normals (sign ignored)
  double distance_m = 0.0;  // from the plane's centroid to the true infinite plane
};
std::vector<PlaneMatch> MatchPlanes(const std::vector<PlanarPolygon>& found, const std::vector<PlanarPolygon>& truth,
                                    double max_angle_deg, double max_distance_m);

}  // namespace perceptbench::p10
