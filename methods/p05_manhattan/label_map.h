// p05 Sec. III-C: the map as one occupancy octree per label (X, Y, Z, None) at 2.5 cm, OctoMap
// (Wurm et al., the paper's [21]; Debian's liboctomap-dev 1.9.7). Every inserted point marks its
// cell occupied in its label's tree (a hit, no ray casting of free space: the paper maps surfaces);
// ICP searches the occupied cell centres of each label.
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <vector>

#include "datasets/core/camera.h"
#include "methods/p05_manhattan/constrained_icp.h"

namespace octomap {
class OcTree;
}

namespace perceptbench::p05 {

class LabelOctreeMap {
 public:
  /// resolution_m: the cell edge, paper Sec. III-C: 2.5 cm.
  explicit LabelOctreeMap(double resolution_m = 0.025);
  ~LabelOctreeMap();
  LabelOctreeMap(const LabelOctreeMap&) = delete;
  LabelOctreeMap& operator=(const LabelOctreeMap&) = delete;

  /// Marks the cell of every point (camera frame, moved to the map by T_map_camera) occupied in its
  /// label's tree.
  void Insert(const LabeledPoints& frame, const Pose& T_map_camera);
  /// Centres of the occupied cells of every label, with their labels (map frame, metres).
  LabeledPoints OccupiedCells() const;
  /// Centres of the occupied cells (every label) inside the axis-aligned box [lo, hi] (map frame):
  /// the ICP's local map.
  LabeledPoints OccupiedCellsIn(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) const;
  /// Occupied cells of one label.
  size_t Cells(ManhattanLabel label) const;
  double resolution_m() const { return resolution_m_; }

 private:
  double resolution_m_;
  std::array<std::unique_ptr<octomap::OcTree>, 4> trees_;  // indexed by ManhattanLabel
};

}  // namespace perceptbench::p05
