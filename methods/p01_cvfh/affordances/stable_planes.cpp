#include "methods/p01_cvfh/affordances/stable_planes.h"

#include <Eigen/Eigenvalues>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/surface/convex_hull.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <queue>
#include <random>
#include <string>
#include <unordered_map>

#include "datasets/core/rng.h"

namespace perceptbench::p01 {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct HullTri {
  int a, b, c;  // hull point indices, counter-clockwise seen from outside
  Eigen::Vector3d n;
  double area;
};

struct Cluster {
  std::vector<int> members;  // triangle indices
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();  // area-weighted normal sum
  double area = 0.0;
  bool alive = true;
  Eigen::Vector3d Mean() const { return sum.normalized(); }
};

double Cross2(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Andrew's monotone chain; counter-clockwise, no collinear points. Fewer than 3 points: as given.
std::vector<Eigen::Vector2d> ConvexHull2D(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() != b.x() ? a.x() < b.x() : a.y() < b.y();
  });
  p.erase(std::unique(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
            return (a - b).squaredNorm() < 1e-24;
          }),
          p.end());
  if (p.size() < 3) return p;
  std::vector<Eigen::Vector2d> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && Cross2(h[k - 2], h[k - 1], p[i]) <= 1e-18) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && Cross2(h[k - 2], h[k - 1], p[i]) <= 1e-18) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

// Signed distance of `q` to the boundary of a counter-clockwise convex polygon (> 0 inside).
double SignedInsideDistance(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& q) {
  if (poly.size() < 3) return -std::numeric_limits<double>::infinity();
  double d = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[(i + 1) % poly.size()];
    const Eigen::Vector2d e = b - a;
    const double len = e.norm();
    if (len <= 0) continue;
    d = std::min(d, (e.x() * (q.y() - a.y()) - e.y() * (q.x() - a.x())) / len);  // left of edge = inside
  }
  return d;
}

std::vector<Eigen::Vector3d> SampleSurface(const Mesh& mesh, int n, uint64_t seed) {
  std::vector<double> cumulative;
  cumulative.reserve(mesh.triangles.size());
  double total = 0;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>(), b = mesh.vertices[t[1]].cast<double>(),
                          c = mesh.vertices[t[2]].cast<double>();
    total += 0.5 * (b - a).cross(c - a).norm();
    cumulative.push_back(total);
  }
  std::vector<Eigen::Vector3d> out;
  if (!(total > 0)) return out;
  Rng rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  out.reserve(n);
  for (int i = 0; i < n; ++i) {
    const double r = unit(rng) * total;
    const size_t k = std::min<size_t>(std::lower_bound(cumulative.begin(), cumulative.end(), r) - cumulative.begin(),
                                      mesh.triangles.size() - 1);
    const auto& t = mesh.triangles[k];
    double u = unit(rng), v = unit(rng);
    if (u + v > 1) {
      u = 1 - u;
      v = 1 - v;
    }
    const Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>(), b = mesh.vertices[t[1]].cast<double>(),
                          c = mesh.vertices[t[2]].cast<double>();
    out.push_back(a + u * (b - a) + v * (c - a));
  }
  return out;
}

Eigen::Matrix3d RotZ(double rad) { return Eigen::AngleAxisd(rad, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

// A kept pose: its points in the support frame in a uniform grid of cell size `radius`, for the
// fixed-radius "has a neighbour" test (exact; a grid instead of PCL's k-d tree because FLANN opens an
// OpenMP region per single-point query, which made this test 20x slower).
class KeptPose {
 public:
  KeptPose(const std::vector<Eigen::Vector3d>& points, double radius) : radius_(radius) {
    for (const auto& p : points) cells_[Key(p)].push_back(p);
  }
  bool HasNeighbour(const Eigen::Vector3d& q) const {
    const auto k = Cell(q);
    const double r2 = radius_ * radius_;
    for (long dx = -1; dx <= 1; ++dx) {
      for (long dy = -1; dy <= 1; ++dy) {
        for (long dz = -1; dz <= 1; ++dz) {
          const auto it = cells_.find(Pack(k[0] + dx, k[1] + dy, k[2] + dz));
          if (it == cells_.end()) continue;
          for (const auto& p : it->second) {
            if ((p - q).squaredNorm() <= r2) return true;
          }
        }
      }
    }
    return false;
  }

 private:
  std::array<long, 3> Cell(const Eigen::Vector3d& p) const {
    return {static_cast<long>(std::floor(p.x() / radius_)), static_cast<long>(std::floor(p.y() / radius_)),
            static_cast<long>(std::floor(p.z() / radius_))};
  }
  static uint64_t Pack(long x, long y, long z) {
    return (static_cast<uint64_t>(x + (1 << 20)) << 42) | (static_cast<uint64_t>(y + (1 << 20)) << 21) |
           static_cast<uint64_t>(z + (1 << 20));
  }
  uint64_t Key(const Eigen::Vector3d& p) const {
    const auto c = Cell(p);
    return Pack(c[0], c[1], c[2]);
  }
  double radius_;
  std::unordered_map<uint64_t, std::vector<Eigen::Vector3d>> cells_;
};

// Fraction of `points` (support frame, then rotated by R about z) without a neighbour in `kept`;
// stops counting once above `max_fraction` (returns 1 then).
double OutlierFraction(const std::vector<Eigen::Vector3d>& points, const Eigen::Matrix3d& R, const KeptPose& kept,
                       double max_fraction) {
  const size_t limit = static_cast<size_t>(max_fraction * points.size());
  size_t outliers = 0;
  for (const auto& p : points) {
    if (!kept.HasNeighbour(R * p) && ++outliers > limit) return 1.0;
  }
  return static_cast<double>(outliers) / points.size();
}

}  // namespace

Status StablePlaneParams::Validate() const {
  auto bad = [](const std::string& field, const std::string& why) {
    return InvalidInput("StablePlaneParams." + field + ": " + why);
  };
  if (!(cluster_angle_deg >= 0.0 && cluster_angle_deg < 45.0)) return bad("cluster_angle_deg", "must be in [0, 45)");
  if (!(min_stability_margin_m >= 0.0 && std::isfinite(min_stability_margin_m))) {
    return bad("min_stability_margin_m", "must be >= 0");
  }
  if (surface_samples < 50 || surface_samples > 200000) return bad("surface_samples", "must be in [50, 200000]");
  if (!(duplicate_distance_fraction > 0.0 && duplicate_distance_fraction < 1.0)) {
    return bad("duplicate_distance_fraction", "must be in (0, 1)");
  }
  if (!(duplicate_max_outlier_fraction >= 0.0 && duplicate_max_outlier_fraction < 1.0)) {
    return bad("duplicate_max_outlier_fraction", "must be in [0, 1)");
  }
  if (!(cpca_ambiguity_ratio >= 0.0 && cpca_ambiguity_ratio < 1.0)) return bad("cpca_ambiguity_ratio", "must be in [0, 1)");
  if (!(yaw_search_step_deg > 0.0 && yaw_search_step_deg <= 90.0)) return bad("yaw_search_step_deg", "must be in (0, 90]");
  return Status::Ok();
}

Result<StablePlaneSet> ComputeStablePlanes(const CadModel& model, const StablePlaneParams& params) {
  PB_RETURN_IF_ERROR(params.Validate());
  const std::string where = "ComputeStablePlanes: model '" + model.id + "'";
  if (model.mesh == nullptr || model.mesh->vertices.size() < 4 || model.mesh->triangles.empty()) {
    return InvalidInput(where + ": fewer than 4 vertices or no triangles");
  }
  PB_RETURN_IF_ERROR(model.mesh->Validate().WithContext(where));
  if (!model.center_of_mass.allFinite()) return InvalidInput(where + ": non-finite center_of_mass");
  const Eigen::Vector3d com = model.center_of_mass.cast<double>();

  // Flat or collinear input makes qhull fail; detect it from the vertex covariance first.
  {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& v : model.mesh->vertices) mean += v.cast<double>();
    mean /= static_cast<double>(model.mesh->vertices.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const auto& v : model.mesh->vertices) cov += (v.cast<double>() - mean) * (v.cast<double>() - mean).transpose();
    const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov, Eigen::EigenvaluesOnly).eigenvalues();
    if (!(ev[0] > 1e-12 * ev[2])) return InvalidInput(where + ": degenerate convex hull (flat or collinear mesh)");
  }

  // --- convex hull (qhull through PCL) ---
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->reserve(model.mesh->vertices.size());
  for (const auto& v : model.mesh->vertices) cloud->push_back(pcl::PointXYZ(v.x(), v.y(), v.z()));
  pcl::ConvexHull<pcl::PointXYZ> hull;
  hull.setInputCloud(cloud);
  hull.setDimension(3);
  pcl::PointCloud<pcl::PointXYZ> hull_points;
  std::vector<pcl::Vertices> polygons;
  hull.reconstruct(hull_points, polygons);
  if (polygons.size() < 4 || hull_points.size() < 4) return InvalidInput(where + ": degenerate convex hull");
  std::vector<Eigen::Vector3d> P;
  P.reserve(hull_points.size());
  for (const auto& p : hull_points) P.emplace_back(p.x, p.y, p.z);
  const Eigen::Vector3d centroid =
      std::accumulate(P.begin(), P.end(), Eigen::Vector3d(Eigen::Vector3d::Zero())) / static_cast<double>(P.size());
  double diameter = 0;
  for (size_t i = 0; i < P.size(); ++i) {
    for (size_t j = i + 1; j < P.size(); ++j) diameter = std::max(diameter, (P[i] - P[j]).squaredNorm());
  }
  diameter = std::sqrt(diameter);

  std::vector<HullTri> tris;
  for (const auto& poly : polygons) {
    for (size_t k = 1; k + 1 < poly.vertices.size(); ++k) {
      HullTri t{static_cast<int>(poly.vertices[0]), static_cast<int>(poly.vertices[k]),
                static_cast<int>(poly.vertices[k + 1]), Eigen::Vector3d::Zero(), 0.0};
      Eigen::Vector3d n = (P[t.b] - P[t.a]).cross(P[t.c] - P[t.a]);
      t.area = 0.5 * n.norm();
      if (!(t.area > 1e-14)) continue;
      n.normalize();
      if (n.dot(P[t.a] - centroid) < 0) {
        n = -n;
        std::swap(t.b, t.c);
      }
      t.n = n;
      tris.push_back(t);
    }
  }
  StablePlaneSet out;
  out.hull_triangles = static_cast<int>(tris.size());

  // --- agglomerative clustering of the triangle normals (Sec. II-B, [6]) ---
  // Closest pair of clusters first (angle between mean normals); a merge is accepted only while every
  // member normal stays within cluster_angle of the merged mean (complete-linkage style, so curved
  // surfaces such as a sphere break into patches instead of chaining into one cluster).
  const double cos_tol = std::cos(params.cluster_angle_deg * kPi / 180.0);
  std::vector<Cluster> clusters;
  clusters.reserve(2 * tris.size());
  for (size_t i = 0; i < tris.size(); ++i) {
    Cluster c;
    c.members = {static_cast<int>(i)};
    c.sum = tris[i].area * tris[i].n;
    c.area = tris[i].area;
    clusters.push_back(std::move(c));
  }
  struct Pair {
    double cos;  // larger first
    int a, b;
    bool operator<(const Pair& o) const {
      if (cos != o.cos) return cos < o.cos;
      return a != o.a ? a > o.a : b > o.b;
    }
  };
  std::priority_queue<Pair> queue;
  for (size_t i = 0; i < tris.size(); ++i) {
    for (size_t j = i + 1; j < tris.size(); ++j) {
      const double c = tris[i].n.dot(tris[j].n);
      if (c >= cos_tol) queue.push({c, static_cast<int>(i), static_cast<int>(j)});
    }
  }
  while (!queue.empty()) {
    const Pair top = queue.top();
    queue.pop();
    if (!clusters[top.a].alive || !clusters[top.b].alive) continue;
    const Eigen::Vector3d merged = (clusters[top.a].sum + clusters[top.b].sum).normalized();
    bool ok = true;
    for (int id : {top.a, top.b}) {
      for (int m : clusters[id].members) ok = ok && tris[m].n.dot(merged) >= cos_tol;
    }
    if (!ok) continue;
    Cluster c;
    c.members = clusters[top.a].members;
    c.members.insert(c.members.end(), clusters[top.b].members.begin(), clusters[top.b].members.end());
    c.sum = clusters[top.a].sum + clusters[top.b].sum;
    c.area = clusters[top.a].area + clusters[top.b].area;
    clusters[top.a].alive = clusters[top.b].alive = false;
    clusters.push_back(std::move(c));
    const int id = static_cast<int>(clusters.size()) - 1;
    const Eigen::Vector3d mean = clusters[id].Mean();
    for (int k = 0; k < id; ++k) {
      if (!clusters[k].alive) continue;
      const double cs = clusters[k].Mean().dot(mean);
      if (cs >= cos_tol) queue.push({cs, k, id});
    }
  }
  std::vector<int> faces;
  for (size_t k = 0; k < clusters.size(); ++k) {
    if (clusters[k].alive) faces.push_back(static_cast<int>(k));
  }
  std::stable_sort(faces.begin(), faces.end(), [&](int i, int j) { return clusters[i].area > clusters[j].area; });
  out.candidate_faces = static_cast<int>(faces.size());

  // --- stability: the projected centre of mass inside the 2D hull of the supporting points ---
  struct Candidate {
    Eigen::Vector3d n;
    double area, margin, com_height;
  };
  std::vector<Candidate> stable;
  for (int f : faces) {
    const Cluster& c = clusters[f];
    const Eigen::Vector3d N = c.Mean();
    double h = -std::numeric_limits<double>::infinity();  // tangent plane N . x = h
    for (const auto& p : P) h = std::max(h, N.dot(p));
    const Eigen::Vector3d e1 = N.unitOrthogonal(), e2 = N.cross(e1);
    std::vector<Eigen::Vector2d> support;
    for (int m : c.members) {
      for (int v : {tris[m].a, tris[m].b, tris[m].c}) support.emplace_back(e1.dot(P[v]), e2.dot(P[v]));
    }
    const double margin = SignedInsideDistance(ConvexHull2D(support), Eigen::Vector2d(e1.dot(com), e2.dot(com)));
    if (!(margin > std::max(params.min_stability_margin_m, 1e-9))) continue;
    stable.push_back({N, c.area, margin, h - N.dot(com)});
  }
  out.stable_faces = static_cast<int>(stable.size());
  if (stable.empty()) return InvalidInput(where + ": no stable face (centre of mass outside every hull face)");

  // --- remove symmetric duplicates: CPCA alignment about the normal + nearest-neighbour check ---
  // Candidate poses are queried with `samples`; kept poses store 4x denser samples, and the
  // neighbour radius is at least twice their spacing, so two samplings of the same surface match
  // (P(no neighbour) = exp(-4 pi) for a uniform sampling) while real geometric differences do not.
  const std::vector<Eigen::Vector3d> samples =
      SampleSurface(*model.mesh, params.surface_samples, StreamSeed(params.seed, model.id, "p01_stable_planes"));
  const std::vector<Eigen::Vector3d> dense =
      SampleSurface(*model.mesh, 4 * params.surface_samples, StreamSeed(params.seed, model.id, "p01_stable_planes_dense"));
  if (samples.empty() || dense.empty()) return InvalidInput(where + ": mesh has zero surface area");
  const double spacing = std::sqrt(model.mesh->SurfaceArea() / dense.size());
  const double radius = std::max(params.duplicate_distance_fraction * diameter, 2.0 * spacing);
  const double yaw_step = params.yaw_search_step_deg * kPi / 180.0;
  std::vector<std::unique_ptr<KeptPose>> kept;
  for (const Candidate& cand : stable) {
    const Eigen::Matrix3d R0 = Eigen::Quaterniond::FromTwoVectors(cand.n, -Eigen::Vector3d::UnitZ()).toRotationMatrix();
    std::vector<Eigen::Vector3d> pts;
    pts.reserve(samples.size());
    for (const auto& s : samples) pts.push_back(R0 * (s - com) + Eigen::Vector3d(0, 0, cand.com_height));
    // CPCA of the points projected on the plane (area-uniform samples = continuous PCA).
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const auto& p : pts) mean += p.head<2>();
    mean /= static_cast<double>(pts.size());
    Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
    for (const auto& p : pts) cov += (p.head<2>() - mean) * (p.head<2>() - mean).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
    const Eigen::Vector2d major = eig.eigenvectors().col(1);
    const double lmax = eig.eigenvalues()[1], lmin = eig.eigenvalues()[0];
    const bool ambiguous = !(lmax > 0) || (lmax - lmin) / lmax < params.cpca_ambiguity_ratio;
    const Eigen::Matrix3d Rz = RotZ(-std::atan2(major.y(), major.x()));  // major axis -> x
    for (auto& p : pts) p = Rz * p;
    const Eigen::Matrix3d R_support_obj = Rz * R0;

    int duplicate_of = -1;
    for (size_t k = 0; k < kept.size() && duplicate_of < 0; ++k) {
      std::vector<double> yaws = {0.0, kPi};  // CPCA's sign ambiguity
      if (ambiguous) {
        for (double y = yaw_step; y < 2 * kPi - 1e-9; y += yaw_step) {
          if (std::abs(y - kPi) > 1e-9) yaws.push_back(y);
        }
      }
      for (double y : yaws) {
        if (OutlierFraction(pts, RotZ(y), *kept[k], params.duplicate_max_outlier_fraction) <=
            params.duplicate_max_outlier_fraction) {
          duplicate_of = static_cast<int>(k);
          break;
        }
      }
    }
    if (duplicate_of >= 0) {
      out.planes[duplicate_of].equivalent_normals_obj.push_back(cand.n);
      continue;
    }
    StablePlane plane;
    plane.normal_obj = cand.n;
    plane.R_support_obj = R_support_obj;
    plane.area_m2 = cand.area;
    plane.stability_margin_m = cand.margin;
    plane.com_height_m = cand.com_height;
    plane.equivalent_normals_obj = {cand.n};
    out.planes.push_back(plane);
    const Eigen::Matrix3d R_kept = Rz * R0;
    std::vector<Eigen::Vector3d> kept_points;
    kept_points.reserve(dense.size());
    for (const auto& s : dense) kept_points.push_back(R_kept * (s - com) + Eigen::Vector3d(0, 0, cand.com_height));
    auto kp = std::make_unique<KeptPose>(kept_points, radius);
    kept.push_back(std::move(kp));
  }
  return out;
}

}  // namespace perceptbench::p01
