#include "datasets/scenes/resting_poses.h"

#include <Eigen/Eigenvalues>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/surface/convex_hull.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <string>

namespace perceptbench {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct HullTri {
  int a, b, c;  // indices into the hull points, ordered so the normal points outward
  Eigen::Vector3d n;
  double area;
};

double Cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

bool InTriangle2(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                 const Eigen::Vector2d& c) {
  const double d1 = Cross2(b - a, p - a), d2 = Cross2(c - b, p - b), d3 = Cross2(a - c, p - c);
  const bool neg = d1 < 0 || d2 < 0 || d3 < 0, pos = d1 > 0 || d2 > 0 || d3 > 0;
  return !(neg && pos);
}

double SegmentDistance2(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

}  // namespace

Status RestingPoseOptions::Validate() const {
  if (!(coplanar_angle_deg >= 0.0 && coplanar_angle_deg < 45.0)) {
    return InvalidInput("RestingPoseOptions.coplanar_angle_deg: must be in [0, 45)");
  }
  if (!(min_stability_margin_m >= 0.0 && std::isfinite(min_stability_margin_m))) {
    return InvalidInput("RestingPoseOptions.min_stability_margin_m: must be >= 0");
  }
  return Status::Ok();
}

Result<std::vector<RestingPose>> ComputeStableRestingPoses(const CadModel& model, const RestingPoseOptions& options) {
  PB_RETURN_IF_ERROR(options.Validate());
  const std::string where = "ComputeStableRestingPoses: model '" + model.id + "'";
  if (model.mesh == nullptr || model.mesh->vertices.size() < 4) return InvalidInput(where + ": fewer than 4 vertices");
  PB_RETURN_IF_ERROR(model.mesh->Validate().WithContext(where));
  if (!model.center_of_mass.allFinite()) return InvalidInput(where + ": non-finite center_of_mass");

  // Flat or collinear input: qhull would fail (noisily); detect it from the vertex covariance.
  {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& v : model.mesh->vertices) mean += v.cast<double>();
    mean /= static_cast<double>(model.mesh->vertices.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const auto& v : model.mesh->vertices) {
      const Eigen::Vector3d d = v.cast<double>() - mean;
      cov += d * d.transpose();
    }
    const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov, Eigen::EigenvaluesOnly).eigenvalues();
    if (!(ev[0] > 1e-12 * ev[2])) {
      return InvalidInput(where + ": degenerate convex hull (flat or collinear mesh)");
    }
  }
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->reserve(model.mesh->vertices.size());
  for (const auto& v : model.mesh->vertices) cloud->push_back(pcl::PointXYZ(v.x(), v.y(), v.z()));
  pcl::ConvexHull<pcl::PointXYZ> hull;
  hull.setInputCloud(cloud);
  hull.setDimension(3);
  pcl::PointCloud<pcl::PointXYZ> hull_points;
  std::vector<pcl::Vertices> polygons;
  hull.reconstruct(hull_points, polygons);
  if (polygons.size() < 4 || hull_points.size() < 4) {
    return InvalidInput(where + ": degenerate convex hull (flat or collinear mesh)");
  }
  std::vector<Eigen::Vector3d> P;
  P.reserve(hull_points.size());
  for (const auto& p : hull_points) P.emplace_back(p.x, p.y, p.z);
  const Eigen::Vector3d centroid =
      std::accumulate(P.begin(), P.end(), Eigen::Vector3d(Eigen::Vector3d::Zero())) / static_cast<double>(P.size());

  std::vector<HullTri> tris;
  for (const auto& poly : polygons) {
    for (size_t k = 1; k + 1 < poly.vertices.size(); ++k) {  // fan, in case a polygon is not a triangle
      HullTri t{static_cast<int>(poly.vertices[0]), static_cast<int>(poly.vertices[k]),
                static_cast<int>(poly.vertices[k + 1]), Eigen::Vector3d::Zero(), 0.0};
      Eigen::Vector3d n = (P[t.b] - P[t.a]).cross(P[t.c] - P[t.a]);
      t.area = 0.5 * n.norm();
      if (!(t.area > 1e-14)) continue;
      n.normalize();
      if (n.dot(P[t.a] - centroid) < 0) {  // orient outward
        n = -n;
        std::swap(t.b, t.c);
      }
      t.n = n;
      tris.push_back(t);
    }
  }
  std::vector<int> order(tris.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int i, int j) { return tris[i].area > tris[j].area; });

  const double cos_tol = std::cos(options.coplanar_angle_deg * kPi / 180.0);
  const Eigen::Vector3d com = model.center_of_mass.cast<double>();
  std::vector<bool> used(tris.size(), false);
  std::vector<RestingPose> poses;
  for (int seed : order) {
    if (used[seed]) continue;
    std::vector<int> group;
    for (int j : order) {
      if (!used[j] && tris[j].n.dot(tris[seed].n) >= cos_tol) {
        used[j] = true;
        group.push_back(j);
      }
    }
    Eigen::Vector3d N = Eigen::Vector3d::Zero();
    double area = 0;
    for (int j : group) {
      N += tris[j].area * tris[j].n;
      area += tris[j].area;
    }
    N.normalize();
    double h = -std::numeric_limits<double>::infinity();  // support plane N . x = h
    for (const auto& p : P) h = std::max(h, N.dot(p));
    // 2D face polygon (union of the group's triangles) in a basis of the plane.
    const Eigen::Vector3d e1 = N.unitOrthogonal(), e2 = N.cross(e1);
    auto to2 = [&](const Eigen::Vector3d& p) { return Eigen::Vector2d(e1.dot(p), e2.dot(p)); };
    const Eigen::Vector2d c2 = to2(com);
    bool inside = false;
    std::map<std::pair<int, int>, int> edges;  // undirected edge -> uses in the group
    for (int j : group) {
      const HullTri& t = tris[j];
      inside |= InTriangle2(c2, to2(P[t.a]), to2(P[t.b]), to2(P[t.c]));
      for (auto [u, v] : {std::pair{t.a, t.b}, std::pair{t.b, t.c}, std::pair{t.c, t.a}}) {
        edges[std::minmax(u, v)]++;
      }
    }
    double dist = std::numeric_limits<double>::infinity();
    for (const auto& [e, uses] : edges) {
      if (uses == 1) dist = std::min(dist, SegmentDistance2(c2, to2(P[e.first]), to2(P[e.second])));
    }
    const double margin = inside ? dist : -dist;
    if (!(margin > std::max(options.min_stability_margin_m, 1e-9))) continue;
    RestingPose pose;
    pose.R_support_obj = Eigen::Quaterniond::FromTwoVectors(N, -Eigen::Vector3d::UnitZ()).toRotationMatrix();
    pose.face_normal_obj = N;
    pose.face_area_m2 = area;
    pose.stability_margin_m = margin;
    pose.com_height_m = h - N.dot(com);
    poses.push_back(pose);
  }
  if (poses.empty()) return InvalidInput(where + ": no stable resting face (centre of mass outside every hull face)");
  std::stable_sort(poses.begin(), poses.end(),
                   [](const RestingPose& a, const RestingPose& b) { return a.face_area_m2 > b.face_area_m2; });
  return poses;
}

}  // namespace perceptbench
