#include "methods/p10_rgbd_mcl/map_size.h"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "datasets/core/check.h"

namespace perceptbench::p10 {

size_t PlanarMapBytes(const std::vector<PlanarPolygon>& polygons) {
  size_t bytes = 0;
  for (const PlanarPolygon& p : polygons) bytes += kPolygonHeaderBytes + kHullVertexBytes * p.hull.size();
  return bytes;
}

OctoMapSize OctoMapOfScans(const std::vector<std::vector<Eigen::Vector3f>>& scans_world,
                           const std::vector<Eigen::Vector3d>& origins_world, double resolution_m,
                           double max_range_m) {
  PB_CHECK(scans_world.size() == origins_world.size()) << scans_world.size() << " scans, " << origins_world.size();
  PB_CHECK(resolution_m > 0) << "resolution_m " << resolution_m;
  octomap::OcTree tree(resolution_m);
  for (size_t s = 0; s < scans_world.size(); ++s) {
    octomap::Pointcloud cloud;
    cloud.reserve(scans_world[s].size());
    for (const Eigen::Vector3f& p : scans_world[s]) cloud.push_back(p.x(), p.y(), p.z());
    const Eigen::Vector3d& o = origins_world[s];
    tree.insertPointCloud(cloud, octomap::point3d(float(o.x()), float(o.y()), float(o.z())), max_range_m);
  }
  std::ostringstream out;
  tree.writeBinary(out);  // converts to maximum likelihood and prunes first
  OctoMapSize size;
  size.bytes = out.str().size();
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) {
    ++size.leaves;
    size.occupied_leaves += tree.isNodeOccupied(*it) ? 1 : 0;
  }
  return size;
}

std::vector<PlaneMatch> MatchPlanes(const std::vector<PlanarPolygon>& found, const std::vector<PlanarPolygon>& truth,
                                    double max_angle_deg, double max_distance_m) {
  std::vector<PlaneMatch> out(found.size());
  const double cos_max = std::cos(max_angle_deg * M_PI / 180.0);
  for (size_t i = 0; i < found.size(); ++i) {
    const Eigen::Vector3d n = found[i].normal.normalized();
    double best = max_distance_m;
    for (size_t t = 0; t < truth.size(); ++t) {
      const Eigen::Vector3d m = truth[t].normal.normalized();
      const double c = std::min(1.0, std::abs(n.dot(m)));
      if (c < cos_max) continue;
      const double d = std::abs(m.dot(found[i].centroid) - truth[t].offset);
      if (d > best) continue;
      best = d;
      out[i] = {int(t), std::acos(c) * 180.0 / M_PI, d};
    }
  }
  return out;
}

}  // namespace perceptbench::p10
