#include "experiments/evaluators/surface_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "datasets/core/check.h"

namespace perceptbench::evaluators {
namespace {

using Eigen::Vector3d;

double PointSegmentDistance(const Vector3d& p, const Vector3d& a, const Vector3d& b) {
  const Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  double t = len2 > 0 ? (p - a).dot(ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

// Ericson 2005, Sec. 5.1.5 ClosestPtPointTriangle (Voronoi regions of the triangle).
Vector3d ClosestPointOnTriangle(const Vector3d& p, const Vector3d& a, const Vector3d& b, const Vector3d& c) {
  const Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
  const Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

bool AllFinite(const Vector3d& p) { return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()); }

}  // namespace

double PointTriangleDistance(const Vector3d& p, const Vector3d& a, const Vector3d& b, const Vector3d& c) {
  const double longest2 = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
  const double area2 = (b - a).cross(c - a).squaredNorm();  // (2 * area)^2
  if (!(area2 > 1e-12 * longest2 * longest2)) {              // degenerate: a segment or a point
    return std::min({PointSegmentDistance(p, a, b), PointSegmentDistance(p, b, c), PointSegmentDistance(p, c, a)});
  }
  return (p - ClosestPointOnTriangle(p, a, b, c)).norm();
}

TriangleMeshDistance::TriangleMeshDistance(const Mesh& mesh) {
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) PB_CHECK(t[k] >= 0 && size_t(t[k]) < mesh.vertices.size()) << "triangle index";
    tris_.push_back({mesh.vertices[t[0]].cast<double>(), mesh.vertices[t[1]].cast<double>(),
                     mesh.vertices[t[2]].cast<double>()});
  }
  if (tris_.empty()) {
    cell_start_ = {0, 0};
    return;
  }
  Eigen::AlignedBox3d box;
  std::vector<double> extents;
  for (const Tri& t : tris_) {
    box.extend(t.a);
    box.extend(t.b);
    box.extend(t.c);
    extents.push_back(std::max({(t.b - t.a).norm(), (t.c - t.b).norm(), (t.a - t.c).norm()}));
  }
  std::nth_element(extents.begin(), extents.begin() + extents.size() / 2, extents.end());
  const double median_edge = extents[extents.size() / 2];
  const Vector3d size = box.sizes();
  const double max_side = std::max({size.x(), size.y(), size.z()});
  // Cells about one typical triangle wide, at most 128 per axis (memory), never zero.
  cell_ = std::max({median_edge, max_side / 128.0, 1e-6});
  origin_ = box.min();
  for (int k = 0; k < 3; ++k) dims_[k] = std::max(1, std::min(128, int(std::ceil(size[k] / cell_)) + 1));
  const size_t cells = size_t(dims_[0]) * dims_[1] * dims_[2];
  auto cell_of = [&](const Vector3d& p, int axis) {
    return std::clamp(int(std::floor((p[axis] - origin_[axis]) / cell_)), 0, dims_[axis] - 1);
  };
  std::vector<std::vector<int>> buckets(cells);
  for (size_t i = 0; i < tris_.size(); ++i) {
    const Tri& t = tris_[i];
    Eigen::AlignedBox3d tb;
    tb.extend(t.a);
    tb.extend(t.b);
    tb.extend(t.c);
    int lo[3], hi[3];
    for (int k = 0; k < 3; ++k) {
      lo[k] = cell_of(tb.min(), k);
      hi[k] = cell_of(tb.max(), k);
    }
    for (int x = lo[0]; x <= hi[0]; ++x) {
      for (int y = lo[1]; y <= hi[1]; ++y) {
        for (int z = lo[2]; z <= hi[2]; ++z) buckets[(size_t(z) * dims_[1] + y) * dims_[0] + x].push_back(int(i));
      }
    }
  }
  cell_start_.assign(cells + 1, 0);
  for (size_t c = 0; c < cells; ++c) cell_start_[c + 1] = cell_start_[c] + int(buckets[c].size());
  cell_items_.reserve(cell_start_.back());
  for (const auto& b : buckets) cell_items_.insert(cell_items_.end(), b.begin(), b.end());
}

double TriangleMeshDistance::Distance(const Vector3d& p, int* triangle) const {
  if (triangle) *triangle = -1;
  if (tris_.empty()) return std::numeric_limits<double>::infinity();
  if (!AllFinite(p)) return std::numeric_limits<double>::quiet_NaN();
  int c[3];
  for (int k = 0; k < 3; ++k) c[k] = std::clamp(int(std::floor((p[k] - origin_[k]) / cell_)), 0, dims_[k] - 1);
  double best = std::numeric_limits<double>::infinity();
  int best_i = -1;
  const int max_ring = std::max({dims_[0], dims_[1], dims_[2]});
  std::vector<char> seen;  // a triangle spans several cells; test it once per query
  seen.assign(tris_.size(), 0);
  for (int r = 0; r <= max_ring; ++r) {
    // Cells at Chebyshev distance exactly r from c (clamped to the grid).
    for (int x = std::max(0, c[0] - r); x <= std::min(dims_[0] - 1, c[0] + r); ++x) {
      for (int y = std::max(0, c[1] - r); y <= std::min(dims_[1] - 1, c[1] + r); ++y) {
        const bool xy_shell = std::abs(x - c[0]) == r || std::abs(y - c[1]) == r;
        for (int z = std::max(0, c[2] - r); z <= std::min(dims_[2] - 1, c[2] + r); ++z) {
          if (!xy_shell && std::abs(z - c[2]) != r) continue;
          const size_t cell = (size_t(z) * dims_[1] + y) * dims_[0] + x;
          for (int k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
            const int i = cell_items_[k];
            if (seen[i]) continue;
            seen[i] = 1;
            const double d = PointTriangleDistance(p, tris_[i].a, tris_[i].b, tris_[i].c);
            if (d < best) {
              best = d;
              best_i = i;
            }
          }
        }
      }
    }
    // Every cell not yet visited is at Chebyshev distance >= r + 1 from c, hence at least r cells away
    // from the projection of p onto the grid box, and p is no closer than its projection (convexity).
    if (best <= r * cell_) break;
  }
  if (triangle) *triangle = best_i;
  return best;
}

std::vector<Vector3d> SampleMeshSurface(const Mesh& mesh, double spacing_m) {
  PB_CHECK(spacing_m > 0) << "spacing_m";
  std::vector<Vector3d> samples;
  if (mesh.triangles.empty()) {
    for (const auto& v : mesh.vertices) samples.push_back(v.cast<double>());
    return samples;
  }
  std::vector<char> used(mesh.vertices.size(), 0);
  for (const auto& t : mesh.triangles) {
    const Vector3d a = mesh.vertices[t[0]].cast<double>(), b = mesh.vertices[t[1]].cast<double>(),
                   c = mesh.vertices[t[2]].cast<double>();
    for (int k = 0; k < 3; ++k) used[t[k]] = 1;
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const int n = std::clamp(int(std::ceil(longest / spacing_m)), 1, 64);
    // Sub-triangles of the n x n barycentric split: "up" (i, j), (i+1, j), (i, j+1) and "down" ones.
    const Vector3d u = (b - a) / n, v = (c - a) / n;
    for (int i = 0; i < n; ++i) {
      for (int j = 0; i + j < n; ++j) {
        samples.push_back(a + (i + 1.0 / 3) * u + (j + 1.0 / 3) * v);
        if (i + j + 1 < n) samples.push_back(a + (i + 2.0 / 3) * u + (j + 2.0 / 3) * v);
      }
    }
  }
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    if (used[i]) samples.push_back(mesh.vertices[i].cast<double>());
  }
  return samples;
}

Mesh VisibleSubmesh(const Mesh& truth, const std::vector<Vector3d>& visible_points, double max_distance_m) {
  const TriangleMeshDistance distance(truth);
  std::vector<char> visible(truth.triangles.size(), 0);
  for (const Vector3d& p : visible_points) {
    int t = -1;
    if (distance.Distance(p, &t) <= max_distance_m && t >= 0) visible[t] = 1;
  }
  Mesh out;
  out.vertices = truth.vertices;
  for (size_t i = 0; i < truth.triangles.size(); ++i) {
    if (visible[i]) out.triangles.push_back(truth.triangles[i]);
  }
  return out;
}

TriangleQuality ComputeTriangleQuality(const Mesh& mesh) {
  TriangleQuality q;
  for (const auto& t : mesh.triangles) {
    const Vector3d a = mesh.vertices[t[0]].cast<double>(), b = mesh.vertices[t[1]].cast<double>(),
                   c = mesh.vertices[t[2]].cast<double>();
    const double la = (b - c).norm(), lb = (c - a).norm(), lc = (a - b).norm();
    const double s = 0.5 * (la + lb + lc);
    const double area = 0.5 * (b - a).cross(c - a).norm();
    // 2 r_in / r_circ = 8 (s-a)(s-b)(s-c) / (a b c); 0 for a degenerate triangle.
    const double prod = la * lb * lc;
    const double ratio = prod > 0 ? std::clamp(8.0 * (s - la) * (s - lb) * (s - lc) / prod, 0.0, 1.0) : 0.0;
    auto angle = [](const Vector3d& u, const Vector3d& v) {
      const double n = u.norm() * v.norm();
      return n > 0 ? std::acos(std::clamp(u.dot(v) / n, -1.0, 1.0)) : 0.0;
    };
    const double min_angle = std::min({angle(b - a, c - a), angle(a - b, c - b), angle(a - c, b - c)});
    ++q.triangles;
    q.mean_radius_ratio += ratio;
    q.mean_min_angle_deg += min_angle * 180.0 / M_PI;
    q.fraction_skinny += ratio < 0.5;
    q.total_area_m2 += area;
  }
  if (q.triangles > 0) {
    q.mean_radius_ratio /= q.triangles;
    q.mean_min_angle_deg /= q.triangles;
    q.fraction_skinny /= q.triangles;
  }
  return q;
}

Status SurfaceScoreOptions::Validate() const {
  if (!(sample_spacing_m > 0 && sample_spacing_m < 1)) return InvalidInput("sample_spacing_m: must be in (0, 1) m");
  if (!(coverage_tolerance_m > 0 && coverage_tolerance_m < 1)) {
    return InvalidInput("coverage_tolerance_m: must be in (0, 1) m");
  }
  if (!(visible_tolerance_m > 0 && visible_tolerance_m < 1)) {
    return InvalidInput("visible_tolerance_m: must be in (0, 1) m");
  }
  return Status::Ok();
}

Result<SurfaceScore> ScoreSurface(const Mesh& reconstruction, const Mesh& truth,
                                  const std::vector<Vector3d>& visible_points, const SurfaceScoreOptions& options) {
  PB_RETURN_IF_ERROR(options.Validate());
  if (reconstruction.vertices.empty()) return InvalidInput("ScoreSurface: empty reconstruction");
  if (visible_points.empty()) return InvalidInput("ScoreSurface: no visible true surface point");
  if (truth.triangles.empty()) return InvalidInput("ScoreSurface: true mesh has no triangle");
  if (!reconstruction.triangles.empty()) {
    PB_RETURN_IF_ERROR(reconstruction.Validate().WithContext("ScoreSurface: reconstruction"));
  }
  for (size_t i = 0; i < reconstruction.vertices.size(); ++i) {
    if (!reconstruction.vertices[i].allFinite()) {
      return InvalidInput("ScoreSurface: reconstruction vertex " + std::to_string(i) + " not finite");
    }
  }
  PB_RETURN_IF_ERROR(truth.Validate().WithContext("ScoreSurface: true mesh"));
  for (size_t i = 0; i < visible_points.size(); ++i) {
    if (!AllFinite(visible_points[i])) return InvalidInput("ScoreSurface: visible point " + std::to_string(i) + " not finite");
  }
  SurfaceScore s;
  s.visible_points = visible_points.size();
  const Mesh visible = VisibleSubmesh(truth, visible_points, options.visible_tolerance_m);
  s.visible_triangles = visible.triangles.size();
  if (visible.triangles.empty()) {
    return InvalidInput("ScoreSurface: no true triangle within visible_tolerance_m of the visible points "
                        "(are both in the same frame?)");
  }
  const TriangleMeshDistance to_truth(visible);
  const std::vector<Vector3d> samples = SampleMeshSurface(reconstruction, options.sample_spacing_m);
  s.reconstruction_samples = samples.size();
  for (const Vector3d& r : samples) {
    const double d = to_truth.Distance(r);
    s.accuracy_mean_m += d;
    s.accuracy_max_m = std::max(s.accuracy_max_m, d);
  }
  s.accuracy_mean_m /= samples.size();

  // Completeness against R's triangles, or against its vertices when it has none (a pure graph).
  Mesh recon_surface = reconstruction;
  if (recon_surface.triangles.empty()) {
    for (size_t i = 0; i < recon_surface.vertices.size(); ++i) recon_surface.triangles.emplace_back(int(i), int(i), int(i));
  }
  const TriangleMeshDistance to_recon(recon_surface);
  size_t covered = 0;
  for (const Vector3d& t : visible_points) {
    const double d = to_recon.Distance(t);
    s.completeness_mean_m += d;
    s.completeness_max_m = std::max(s.completeness_max_m, d);
    covered += d <= options.coverage_tolerance_m;
  }
  s.completeness_mean_m /= visible_points.size();
  s.coverage = double(covered) / visible_points.size();
  s.chamfer_m = 0.5 * (s.accuracy_mean_m + s.completeness_mean_m);
  s.hausdorff_m = std::max(s.accuracy_max_m, s.completeness_max_m);
  s.quality = ComputeTriangleQuality(reconstruction);
  return s;
}

}  // namespace perceptbench::evaluators
