#include "datasets/scenes/resting_poses.h"

#include <Eigen/Eigenvalues>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/surface/convex_hull.h>

#include <algorithm>
#include <limits>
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

/// Solid angle (steradians) of triangle (a, b, c) seen from the origin (Van Oosterom and Strackee 1983).
double TriangleSolidAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const double la = a.norm(), lb = b.norm(), lc = c.norm();
  const double num = std::abs(a.dot(b.cross(c)));
  const double den = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
  return 2.0 * std::atan2(num, den);
}

/// One hull face: coplanar hull triangles merged (RestingPoseOptions::coplanar_angle_deg).
struct HullFace {
  Eigen::Vector3d n = Eigen::Vector3d::Zero();  // outward unit normal
  double area = 0.0;
  double margin = 0.0;        // COM projection's distance to the boundary, > 0 inside
  double com_height = 0.0;
  double solid_angle = 0.0;   // subtended at the centre of mass, steradians
  std::vector<std::pair<int, int>> boundary;  // edges used once in the face (hull point indices)
  int rolls_over = -1;        // unstable: the boundary edge the COM projection lies furthest beyond
};

/// Faces of the hull triangles (largest-area seed first), with margins, solid angles and roll edges.
std::vector<HullFace> BuildFaces(const std::vector<Eigen::Vector3d>& P, const std::vector<HullTri>& tris,
                                 const Eigen::Vector3d& com, double cos_tol) {
  std::vector<int> order(tris.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int i, int j) { return tris[i].area > tris[j].area; });
  std::vector<bool> used(tris.size(), false);
  std::vector<HullFace> faces;
  for (int seed : order) {
    if (used[seed]) continue;
    HullFace f;
    std::vector<int> group;
    for (int j : order) {
      if (!used[j] && tris[j].n.dot(tris[seed].n) >= cos_tol) {
        used[j] = true;
        group.push_back(j);
        f.n += tris[j].area * tris[j].n;
        f.area += tris[j].area;
      }
    }
    f.n.normalize();
    double h = -std::numeric_limits<double>::infinity();  // support plane N . x = h
    for (const auto& p : P) h = std::max(h, f.n.dot(p));
    f.com_height = h - f.n.dot(com);
    // 2D face polygon (union of the group's triangles) in a basis of the plane.
    const Eigen::Vector3d e1 = f.n.unitOrthogonal(), e2 = f.n.cross(e1);
    auto to2 = [&](const Eigen::Vector3d& p) { return Eigen::Vector2d(e1.dot(p), e2.dot(p)); };
    const Eigen::Vector2d c2 = to2(com);
    bool inside = false;
    std::map<std::pair<int, int>, int> edges;  // undirected edge -> uses in the group
    for (int j : group) {
      const HullTri& t = tris[j];
      inside |= InTriangle2(c2, to2(P[t.a]), to2(P[t.b]), to2(P[t.c]));
      f.solid_angle += TriangleSolidAngle(P[t.a] - com, P[t.b] - com, P[t.c] - com);
      for (auto [u, v] : {std::pair{t.a, t.b}, std::pair{t.b, t.c}, std::pair{t.c, t.a}}) edges[std::minmax(u, v)]++;
    }
    double dist = std::numeric_limits<double>::infinity(), beyond = -std::numeric_limits<double>::infinity();
    Eigen::Vector2d centre2 = Eigen::Vector2d::Zero();
    for (int j : group) centre2 += (to2(P[tris[j].a]) + to2(P[tris[j].b]) + to2(P[tris[j].c])) / (3.0 * group.size());
    for (const auto& [e, uses] : edges) {
      if (uses != 1) continue;
      const Eigen::Vector2d a = to2(P[e.first]), b = to2(P[e.second]);
      dist = std::min(dist, SegmentDistance2(c2, a, b));
      // How far the COM projection lies beyond the edge's line (positive outside the face).
      Eigen::Vector2d out(b.y() - a.y(), a.x() - b.x());
      out.normalize();
      if (out.dot(centre2 - a) > 0) out = -out;
      if (const double d = out.dot(c2 - a); d > beyond) {
        beyond = d;
        f.rolls_over = static_cast<int>(f.boundary.size());
      }
      f.boundary.push_back(e);
    }
    f.margin = inside ? dist : -dist;
    faces.push_back(std::move(f));
  }
  return faces;
}

/// Each face's quasi-static probability mass (solid angle / 4 pi) moved along the roll edges to the
/// stable face it ends on; `stable[i]` says which faces are stable.
std::vector<double> QuasiStaticMass(const std::vector<HullFace>& faces, const std::vector<bool>& stable) {
  std::map<std::pair<int, int>, std::vector<int>> faces_of_edge;
  for (size_t i = 0; i < faces.size(); ++i) {
    for (const auto& e : faces[i].boundary) faces_of_edge[e].push_back(static_cast<int>(i));
  }
  std::vector<double> mass(faces.size(), 0.0);
  for (size_t i = 0; i < faces.size(); ++i) {
    int at = static_cast<int>(i);
    for (size_t step = 0; step <= faces.size() && at >= 0 && !stable[at]; ++step) {
      const HullFace& f = faces[at];
      int next = -1;
      if (f.rolls_over >= 0) {
        for (int g : faces_of_edge[f.boundary[f.rolls_over]]) {
          if (g != at) next = g;
        }
      }
      at = next;
    }
    if (at >= 0 && stable[at]) mass[at] += faces[i].solid_angle / (4.0 * kPi);
  }
  return mass;
}

Result<std::vector<RestingPose>> BuildPoses(const std::vector<Eigen::Vector3d>& P, const std::vector<HullTri>& tris,
                                            const Eigen::Vector3d& com, const RestingPoseOptions& options,
                                            const std::string& where) {
  const double cos_tol = std::cos(options.coplanar_angle_deg * kPi / 180.0);
  const std::vector<HullFace> faces = BuildFaces(P, tris, com, cos_tol);
  std::vector<bool> stable(faces.size());
  for (size_t i = 0; i < faces.size(); ++i) stable[i] = faces[i].margin > std::max(options.min_stability_margin_m, 1e-9);
  const std::vector<double> mass = QuasiStaticMass(faces, stable);
  std::vector<RestingPose> poses;
  for (size_t i = 0; i < faces.size(); ++i) {
    if (!stable[i]) continue;
    const HullFace& f = faces[i];
    RestingPose pose;
    pose.R_support_obj = Eigen::Quaterniond::FromTwoVectors(f.n, -Eigen::Vector3d::UnitZ()).toRotationMatrix();
    pose.face_normal_obj = f.n;
    pose.face_area_m2 = f.area;
    pose.stability_margin_m = f.margin;
    pose.com_height_m = f.com_height;
    pose.quasi_static_probability = mass[i];
    poses.push_back(pose);
  }
  if (poses.empty()) return InvalidInput(where + ": no stable resting face (centre of mass outside every hull face)");
  std::stable_sort(poses.begin(), poses.end(),
                   [](const RestingPose& a, const RestingPose& b) { return a.face_area_m2 > b.face_area_m2; });
  return poses;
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
  return BuildPoses(P, tris, model.center_of_mass.cast<double>(), options, where);
}

double RestingPoseWeight(const RestingPose& pose, RestingPoseWeighting weighting) {
  return weighting == RestingPoseWeighting::kQuasiStatic ? pose.quasi_static_probability : pose.face_area_m2;
}

}  // namespace perceptbench
