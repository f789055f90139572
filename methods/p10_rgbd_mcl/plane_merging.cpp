#include "methods/p10_rgbd_mcl/plane_merging.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "datasets/core/check.h"
#include "datasets/core/param_checks.h"

namespace perceptbench::p10 {
namespace {

constexpr double kPi = 3.14159265358979323846;

const std::vector<Eigen::Vector3d>& PointsOf(const PlanarPolygon& p) { return p.support.empty() ? p.hull : p.support; }

// The merged plane of `members`: a PCA fit over their points, each point weighted by the count it
// stands for; the normal keeps the side of the largest member.
PlanarPolygon Merge(const std::vector<const PlanarPolygon*>& members, size_t max_support) {
  std::vector<Eigen::Vector3d> points;
  std::vector<double> weights;
  size_t count = 0;
  for (const PlanarPolygon* m : members) {
    const std::vector<Eigen::Vector3d>& pts = PointsOf(*m);
    const double w = pts.empty() ? 0.0 : double(std::max<size_t>(m->point_count, 1)) / double(pts.size());
    for (const Eigen::Vector3d& p : pts) {
      points.push_back(p);
      weights.push_back(w);
    }
    count += m->point_count;
  }
  if (members.size() == 1 || points.size() < 3) return *members.front();
  Eigen::Vector3d n, centroid;
  double d = 0.0;
  FitPlane(points, weights, &n, &d, &centroid);
  if (n.dot(members.front()->normal) < 0) n = -n, d = -d;
  // The hull spans the members' hulls too (their support is a subset of their points).
  std::vector<Eigen::Vector3d> outline = points;
  for (const PlanarPolygon* m : members) outline.insert(outline.end(), m->hull.begin(), m->hull.end());
  PlanarPolygon out = PolygonOnPlane(outline, n, d, max_support);
  out.support.clear();
  for (size_t k = 0, keep = std::min(points.size(), max_support); k < keep; ++k) {
    out.support.push_back(points[k * points.size() / keep]);
  }
  out.centroid = centroid - (n.dot(centroid) - d) * n;  // the weighted centroid on the plane
  out.point_count = count;
  out.colour = members.front()->colour;
  return out;
}

}  // namespace

Status PlaneMergingParams::Validate() const {
  PB_RETURN_IF_ERROR(params::RequireGreater("submap_radius_m", submap_radius_m, 0.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("max_angle_deg", max_angle_deg, 0.0, 90.0));
  PB_RETURN_IF_ERROR(params::RequireAtLeast("max_offset_m", max_offset_m, 0.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("min_overlap", min_overlap, 0.0, 1.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("max_support", max_support, 3, 10000000));
  return Status::Ok();
}

double OverlapFraction(const PlanarPolygon& from, const PlanarPolygon& onto) {
  const std::vector<Eigen::Vector3d>& pts = PointsOf(from);
  if (pts.empty() || onto.hull.size() < 3) return 0.0;
  Eigen::Vector3d u, v;
  PlaneBasis(onto.normal, &u, &v);
  std::vector<Eigen::Vector2d> hull;
  for (const Eigen::Vector3d& h : onto.hull) hull.emplace_back(u.dot(h), v.dot(h));
  size_t inside = 0;
  for (const Eigen::Vector3d& p : pts) inside += InsideConvex2d(hull, Eigen::Vector2d(u.dot(p), v.dot(p))) ? 1 : 0;
  return double(inside) / double(pts.size());
}

std::vector<PlanarPolygon> MergePlanes(const std::vector<PlanarPolygon>& observations, const Eigen::Vector3d& centre,
                                       const PlaneMergingParams& params) {
  PB_CHECK(params.Validate().ok()) << params.Validate().message();
  std::vector<size_t> stack;
  for (size_t i = 0; i < observations.size(); ++i) {
    if ((observations[i].centroid - centre).norm() <= params.submap_radius_m) stack.push_back(i);
  }
  std::stable_sort(stack.begin(), stack.end(), [&](size_t a, size_t b) {
    return observations[a].point_count > observations[b].point_count;
  });
  const double cos_max = std::cos(params.max_angle_deg * kPi / 180.0);
  std::vector<bool> used(observations.size(), false);
  std::vector<PlanarPolygon> out;
  for (size_t s : stack) {
    if (used[s]) continue;
    used[s] = true;
    const PlanarPolygon& seed = observations[s];
    std::vector<const PlanarPolygon*> members{&seed};
    for (size_t c : stack) {
      if (used[c]) continue;
      const PlanarPolygon& cand = observations[c];
      if (seed.normal.dot(cand.normal) < cos_max) continue;
      if (std::abs(seed.normal.dot(cand.centroid) - seed.offset) >= params.max_offset_m) continue;
      const bool seed_larger = seed.point_count >= cand.point_count;
      const double overlap = params.overlap == OverlapDirection::kCandidateInSeed || seed_larger
                                 ? OverlapFraction(cand, seed)
                                 : OverlapFraction(seed, cand);
      if (overlap <= params.min_overlap) continue;
      used[c] = true;
      members.push_back(&cand);
    }
    out.push_back(Merge(members, size_t(params.max_support)));
  }
  return out;
}

}  // namespace perceptbench::p10
