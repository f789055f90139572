#include "methods/p05_manhattan/label_map.h"

#include <octomap/OcTree.h>

namespace perceptbench::p05 {

LabelOctreeMap::LabelOctreeMap(double resolution_m) : resolution_m_(resolution_m) {
  for (auto& tree : trees_) tree = std::make_unique<octomap::OcTree>(resolution_m);
}

LabelOctreeMap::~LabelOctreeMap() = default;

void LabelOctreeMap::Insert(const LabeledPoints& frame, const Pose& T_map_camera) {
  const Eigen::Matrix3f R = T_map_camera.linear().cast<float>();
  const Eigen::Vector3f t = T_map_camera.translation().cast<float>();
  for (size_t i = 0; i < frame.size(); ++i) {
    const Eigen::Vector3f p = R * frame.points[i] + t;
    octomap::OcTreeKey key;
    octomap::OcTree& tree = *trees_[static_cast<size_t>(frame.labels[i])];
    if (!tree.coordToKeyChecked(octomap::point3d(p.x(), p.y(), p.z()), key)) continue;  // outside the tree
    // lazy_eval: no pruning, so every occupied leaf stays one 2.5 cm cell.
    tree.updateNode(key, true, /*lazy_eval=*/true);
  }
}

LabeledPoints LabelOctreeMap::OccupiedCells() const {
  LabeledPoints cells;
  for (size_t l = 0; l < trees_.size(); ++l) {
    const octomap::OcTree& tree = *trees_[l];
    for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
      if (!tree.isNodeOccupied(*it)) continue;
      const octomap::point3d c = it.getCoordinate();
      cells.points.emplace_back(c.x(), c.y(), c.z());
      cells.labels.push_back(static_cast<ManhattanLabel>(l));
    }
  }
  return cells;
}

LabeledPoints LabelOctreeMap::OccupiedCellsIn(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) const {
  LabeledPoints cells;
  const octomap::point3d min(lo.x(), lo.y(), lo.z()), max(hi.x(), hi.y(), hi.z());
  for (size_t l = 0; l < trees_.size(); ++l) {
    const octomap::OcTree& tree = *trees_[l];
    for (auto it = tree.begin_leafs_bbx(min, max), end = tree.end_leafs_bbx(); it != end; ++it) {
      if (!tree.isNodeOccupied(*it)) continue;
      const octomap::point3d c = it.getCoordinate();
      cells.points.emplace_back(c.x(), c.y(), c.z());
      cells.labels.push_back(static_cast<ManhattanLabel>(l));
    }
  }
  return cells;
}

size_t LabelOctreeMap::Cells(ManhattanLabel label) const {
  const octomap::OcTree& tree = *trees_[static_cast<size_t>(label)];
  size_t n = 0;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) n += tree.isNodeOccupied(*it) ? 1 : 0;
  return n;
}

}  // namespace perceptbench::p05
