#include "methods/p07_odufinder/over_segmentation.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <utility>

#include "datasets/core/param_checks.h"

namespace perceptbench::p07 {

Status OverSegmentationParams::Validate() const {
  PB_RETURN_IF_ERROR(params::RequireFinite("a_keypoints", a_keypoints));
  PB_RETURN_IF_ERROR(params::RequireGreater("k_slope", k_slope, 0.0));
  PB_RETURN_IF_ERROR(params::RequireAtLeast("r2_min", r2_min, 0.0));
  PB_RETURN_IF_ERROR(params::RequireFinite("r2_max", r2_max));
  if (r2_min > r2_max) {
    return params::FieldError("r2_min", "must be <= r2_max (" + params::FormatNumber(r2_min) + " > " +
                                            params::FormatNumber(r2_max) + ")");
  }
  PB_RETURN_IF_ERROR(params::RequireAtLeast("fixed_radius_px", fixed_radius_px, 0.0));
  PB_RETURN_IF_ERROR(params::RequireAtLeast("core_min_unassigned", core_min_unassigned, 0));
  return Status::Ok();
}

double Eq1Value(double keypoints, const OverSegmentationParams& p) {
  const double logsig = 1.0 / (1.0 + std::exp(-p.k_slope * (keypoints - p.a_keypoints)));
  return (p.r2_max - p.r2_min) * (1.0 - logsig) + p.r2_min;
}

double GrowingRadiusPx(double keypoints, const OverSegmentationParams& p) {
  if (p.fixed_radius_px > 0.0) return p.fixed_radius_px;
  const double value = Eq1Value(keypoints, p);
  return p.units == RadiusUnits::kSquared ? std::sqrt(value) : value;
}

namespace {

// Points bucketed in square cells of side `cell` pixels; Neighbours lists the points within `radius`
// of point i (itself excluded), nearest first (ties by index), as ANN's fixed-radius search of the
// reference code returns them.
class CellGrid {
 public:
  CellGrid(const std::vector<PointUv>& points, double radius)
      : points_(points), cell_(radius > 0.0 ? radius : 1.0), r2_(radius * radius) {
    for (size_t i = 0; i < points.size(); ++i) cells_[Key(CellOf(points[i].u), CellOf(points[i].v))].push_back(int(i));
  }
  void Neighbours(int i, std::vector<int>* out) const {
    out->clear();
    const int64_t cu = CellOf(points_[i].u), cv = CellOf(points_[i].v);
    for (int64_t du = -1; du <= 1; ++du) {
      for (int64_t dv = -1; dv <= 1; ++dv) {
        const auto it = cells_.find(Key(cu + du, cv + dv));
        if (it == cells_.end()) continue;
        for (const int j : it->second) {
          const double eu = double(points_[j].u) - points_[i].u, ev = double(points_[j].v) - points_[i].v;
          const double d2 = eu * eu + ev * ev;
          if (j != i && d2 <= r2_) scratch_.push_back({d2, j});
        }
      }
    }
    std::sort(scratch_.begin(), scratch_.end());
    for (const auto& [d2, j] : scratch_) out->push_back(j);
    scratch_.clear();
  }

 private:
  int64_t CellOf(float x) const { return static_cast<int64_t>(std::floor(double(x) / cell_)); }
  static int64_t Key(int64_t a, int64_t b) { return (a << 32) ^ (b & 0xffffffffLL); }
  const std::vector<PointUv>& points_;
  double cell_, r2_;
  std::unordered_map<int64_t, std::vector<int>> cells_;
  mutable std::vector<std::pair<double, int>> scratch_;
};

}  // namespace

std::vector<int> GrowRegions(const std::vector<PointUv>& points, double radius_px, CoreRule rule,
                             int core_min_unassigned) {
  const CellGrid grid(points, radius_px);
  std::vector<int> cluster(points.size(), -1);
  std::vector<int> stack, neighbours;
  int next = 0;
  for (size_t seed = 0; seed < points.size(); ++seed) {
    if (cluster[seed] >= 0) continue;
    const int id = next++;
    cluster[seed] = id;
    stack.assign(1, static_cast<int>(seed));
    while (!stack.empty()) {
      const int p = stack.back();
      stack.pop_back();
      grid.Neighbours(p, &neighbours);
      int unassigned = 0;
      for (const int n : neighbours) unassigned += cluster[n] < 0;
      if (rule == CoreRule::kReference && unassigned <= core_min_unassigned) continue;
      for (const int n : neighbours) {
        if (cluster[n] >= 0) continue;
        cluster[n] = id;
        stack.push_back(n);
      }
    }
  }
  return cluster;
}

}  // namespace perceptbench::p07
