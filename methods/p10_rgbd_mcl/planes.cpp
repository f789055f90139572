#include "methods/p10_rgbd_mcl/planes.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <limits>
#include <cmath>
#include <numeric>

#include "datasets/core/check.h"

namespace perceptbench::p10 {
namespace {

double Cross2d(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

double SegmentDistance2d(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

// Union-find over triangle indices.
int Find(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

}  // namespace

void PlaneBasis(const Eigen::Vector3d& n, Eigen::Vector3d* u, Eigen::Vector3d* v) {
  const Eigen::Vector3d helper = std::abs(n.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  *u = helper.cross(n).normalized();
  *v = n.cross(*u);
}

void FitPlane(const std::vector<Eigen::Vector3d>& points, const std::vector<double>& weights, Eigen::Vector3d* normal,
              double* offset, Eigen::Vector3d* centroid) {
  PB_CHECK(points.size() >= 3 && (weights.empty() || weights.size() == points.size()));
  double total = 0.0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < points.size(); ++i) {
    const double w = weights.empty() ? 1.0 : weights[i];
    mean += w * points[i];
    total += w;
  }
  mean /= total;
  // The lower triangle only: SelfAdjointEigenSolver reads no other entry.
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  auto add = [&cov](const Eigen::Vector3d& wd, const Eigen::Vector3d& d) {
    for (int c = 0; c < 3; ++c) {
      for (int r = c; r < 3; ++r) cov(r, c) += wd(r) * d(c);
    }
  };
  if (weights.empty()) {
    for (const Eigen::Vector3d& p : points) {
      const Eigen::Vector3d d = p - mean;
      add(d, d);
    }
  } else {
    for (size_t i = 0; i < points.size(); ++i) {
      const Eigen::Vector3d d = points[i] - mean;
      add(weights[i] * d, d);
    }
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  *normal = eig.eigenvectors().col(0).normalized();
  *offset = normal->dot(mean);
  *centroid = mean;
}

// Akl-Toussaint: drops the points strictly inside the polygon of the eight extreme points (along x,
// x + y, y, y - x and their negatives, counter-clockwise); none of them is a hull vertex.
void DropInteriorPoints(std::vector<Eigen::Vector2d>* p) {
  if (p->size() < 64) return;
  // One pass for the eight extremes: the first point of largest d . q per direction d (as
  // max_element), d = (1, 0), (1, 1), (0, 1), (-1, 1) and their negatives; d . q written out (the
  // products by +-1 and 0 are exact, so the sums are d . q's).
  auto projections = [](const Eigen::Vector2d& q, double* t) {
    const double x = q.x(), y = q.y();
    t[0] = x, t[1] = x + y, t[2] = y, t[3] = y - x;
    t[4] = -x, t[5] = -x - y, t[6] = -y, t[7] = x - y;
  };
  size_t best[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  double top[8], t[8];
  projections((*p)[0], top);
  for (size_t i = 1; i < p->size(); ++i) {
    projections((*p)[i], t);
    for (int k = 0; k < 8; ++k) {
      if (top[k] < t[k]) top[k] = t[k], best[k] = i;
    }
  }
  std::vector<Eigen::Vector2d> octagon;
  for (size_t i : best) {
    if (octagon.empty() || (*p)[i] != octagon.back()) octagon.push_back((*p)[i]);
  }
  while (octagon.size() > 1 && octagon.front() == octagon.back()) octagon.pop_back();
  if (octagon.size() < 3) return;
  const size_t m = octagon.size();
  auto strictly_inside = [&](const Eigen::Vector2d& q) {
    for (size_t i = 0; i + 1 < m; ++i) {
      if (Cross2d(octagon[i], octagon[i + 1], q) <= 0) return false;
    }
    return !(Cross2d(octagon[m - 1], octagon[0], q) <= 0);
  };
  p->erase(std::remove_if(p->begin(), p->end(), strictly_inside), p->end());
}

std::vector<Eigen::Vector2d> ConvexHull2d(std::vector<Eigen::Vector2d> p) {
  DropInteriorPoints(&p);
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  std::vector<Eigen::Vector2d> hull(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && Cross2d(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && Cross2d(hull[k - 2], hull[k - 1], p[i - 1]) <= 0) --k;
    hull[k++] = p[i - 1];
  }
  hull.resize(k - 1);
  return hull;
}

double PolygonArea2d(const std::vector<Eigen::Vector2d>& poly) {
  double a = 0.0;
  for (size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d& p = poly[i];
    const Eigen::Vector2d& q = poly[(i + 1) % poly.size()];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

bool InsideConvex2d(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& p) {
  if (hull.size() < 3) return false;
  for (size_t i = 0; i < hull.size(); ++i) {
    if (Cross2d(hull[i], hull[(i + 1) % hull.size()], p) < -1e-12) return false;
  }
  return true;
}

PlanarPolygon PolygonOnPlane(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& normal, double offset,
                             size_t max_support) {
  PlanarPolygon poly;
  poly.normal = normal.normalized();
  poly.offset = offset;
  poly.point_count = points.size();
  if (points.empty()) return poly;
  Eigen::Vector3d u, v;
  PlaneBasis(poly.normal, &u, &v);
  std::vector<Eigen::Vector2d> flat;
  flat.reserve(points.size());
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) {
    flat.emplace_back(u.dot(p), v.dot(p));
    mean += p;
  }
  mean /= double(points.size());
  poly.centroid = mean - (poly.normal.dot(mean) - offset) * poly.normal;
  const std::vector<Eigen::Vector2d> hull = ConvexHull2d(std::move(flat));
  for (const Eigen::Vector2d& h : hull) poly.hull.push_back(h.x() * u + h.y() * v + offset * poly.normal);
  poly.area_m2 = hull.size() >= 3 ? PolygonArea2d(hull) : 0.0;
  const size_t keep = std::min(points.size(), std::max<size_t>(max_support, 1));
  for (size_t k = 0; k < keep; ++k) poly.support.push_back(points[k * points.size() / keep]);
  return poly;
}

double DistanceToConvex2d(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& p) {
  if (InsideConvex2d(hull, p)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < hull.size(); ++i) best = std::min(best, SegmentDistance2d(hull[i], hull[(i + 1) % hull.size()], p));
  return best;
}

double PolygonDistance(const PlanarPolygon& poly, const Eigen::Vector3d& p) {
  Eigen::Vector3d u, v;
  PlaneBasis(poly.normal, &u, &v);
  std::vector<Eigen::Vector2d> hull;
  for (const Eigen::Vector3d& h : poly.hull) hull.emplace_back(u.dot(h), v.dot(h));
  const double across = DistanceToConvex2d(hull, Eigen::Vector2d(u.dot(p), v.dot(p)));
  const double along = poly.normal.dot(p) - poly.offset;
  return std::sqrt(across * across + along * along);
}

std::vector<PlanarPolygon> PolygonsFromMesh(const Mesh& mesh, double angle_tolerance_rad, double offset_tolerance_m) {
  const size_t nt = mesh.triangles.size();
  std::vector<Eigen::Vector3d> normal(nt);
  std::vector<double> offset(nt);
  std::vector<bool> good(nt, false);
  for (size_t t = 0; t < nt; ++t) {
    const Eigen::Vector3i& tri = mesh.triangles[t];
    const Eigen::Vector3d a = mesh.vertices[tri[0]].cast<double>(), b = mesh.vertices[tri[1]].cast<double>(),
                          c = mesh.vertices[tri[2]].cast<double>();
    const Eigen::Vector3d n = (b - a).cross(c - a);
    if (!(0.5 * n.norm() >= 1e-9)) continue;
    normal[t] = n.normalized();
    offset[t] = normal[t].dot(a);
    good[t] = true;
  }
  std::vector<int> parent(nt);
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<int> owner(mesh.vertices.size(), -1);  // a triangle using the vertex
  const double cos_tol = std::cos(angle_tolerance_rad);
  for (size_t t = 0; t < nt; ++t) {
    if (!good[t]) continue;
    for (int k = 0; k < 3; ++k) {
      int& o = owner[mesh.triangles[t][k]];
      if (o < 0) {
        o = int(t);
      } else if (normal[o].dot(normal[t]) >= cos_tol && std::abs(offset[o] - offset[t]) <= offset_tolerance_m) {
        parent[Find(parent, int(t))] = Find(parent, o);
      }
    }
  }
  std::vector<int> group_of(nt, -1);
  std::vector<std::vector<size_t>> groups;
  for (size_t t = 0; t < nt; ++t) {
    if (!good[t]) continue;
    const int root = Find(parent, int(t));
    if (group_of[root] < 0) {
      group_of[root] = int(groups.size());
      groups.emplace_back();
    }
    groups[group_of[root]].push_back(t);
  }
  std::vector<PlanarPolygon> out;
  for (const std::vector<size_t>& g : groups) {
    std::vector<Eigen::Vector3d> corners;
    for (size_t t : g) {
      for (int k = 0; k < 3; ++k) corners.push_back(mesh.vertices[mesh.triangles[t][k]].cast<double>());
    }
    PlanarPolygon poly = PolygonOnPlane(corners, normal[g.front()], offset[g.front()], 0);
    poly.support.clear();
    poly.point_count = corners.size();
    if (!mesh.colors.empty()) poly.colour = mesh.colors[mesh.triangles[g.front()][0]];
    out.push_back(std::move(poly));
  }
  return out;
}

Mesh PolygonsToMesh(const std::vector<PlanarPolygon>& polygons) {
  Mesh mesh;
  for (const PlanarPolygon& poly : polygons) {
    if (poly.hull.size() < 3) continue;
    const int base = int(mesh.vertices.size());
    for (const Eigen::Vector3d& h : poly.hull) {
      mesh.vertices.push_back(h.cast<float>());
      mesh.normals.push_back(poly.normal.cast<float>());
      mesh.colors.push_back(poly.colour);
    }
    for (int k = 1; k + 1 < int(poly.hull.size()); ++k) mesh.triangles.emplace_back(base, base + k, base + k + 1);
  }
  return mesh;
}

}  // namespace perceptbench::p10
