#include "methods/p05_manhattan/constrained_icp.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <unordered_map>

#include "datasets/core/param_checks.h"

namespace perceptbench::p05 {
namespace {

constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;

// The rigid motion that best maps `from` onto `to` (least squares): rotation by SVD of the centred
// cross-covariance, translation = mean(to) - R mean(from).
Pose KabschUpdate(const std::vector<Eigen::Vector3d>& from, const std::vector<Eigen::Vector3d>& to) {
  Eigen::Vector3d mean_from = Eigen::Vector3d::Zero(), mean_to = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < from.size(); ++i) {
    mean_from += from[i];
    mean_to += to[i];
  }
  mean_from /= double(from.size());
  mean_to /= double(to.size());
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < from.size(); ++i) H += (from[i] - mean_from) * (to[i] - mean_to).transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  if ((svd.matrixV() * svd.matrixU().transpose()).determinant() < 0.0) D(2, 2) = -1.0;
  Pose update = Pose::Identity();
  update.linear() = svd.matrixV() * D * svd.matrixU().transpose();
  update.translation() = mean_to - update.linear() * mean_from;
  return update;
}

}  // namespace

LabeledPoints LabeledPointsOf(const OrientedGrid& grid, const std::vector<ManhattanLabel>& labels, bool keep_none) {
  LabeledPoints out;
  const size_t n = std::min(grid.points.size(), labels.size());
  for (size_t i = 0; i < n; ++i) {
    if (!grid.points[i].allFinite()) continue;
    if (labels[i] == ManhattanLabel::kNone && !keep_none) continue;
    out.points.push_back(grid.points[i]);
    out.labels.push_back(labels[i]);
  }
  return out;
}

LabeledIndex::LabeledIndex(const LabeledPoints& map) {
  for (size_t i = 0; i < map.size(); ++i) {
    std::vector<float>& xyz = per_label_[static_cast<size_t>(map.labels[i])].xyz;
    xyz.insert(xyz.end(), {map.points[i].x(), map.points[i].y(), map.points[i].z()});
  }
  for (PerLabel& entry : per_label_) entry.tree = std::make_unique<NearestPointTree>(entry.xyz);
}

bool LabeledIndex::Nearest(ManhattanLabel label, const Eigen::Vector3f& query, Eigen::Vector3f* point,
                           float* squared_m2) const {
  return NearestBelow(label, query, std::numeric_limits<float>::max(), point, squared_m2);
}

bool LabeledIndex::NearestBelow(ManhattanLabel label, const Eigen::Vector3f& query, float bound_m2,
                                Eigen::Vector3f* point, float* squared_m2) const {
  const PerLabel& entry = per_label_[static_cast<size_t>(label)];
  int row = -1;
  if (!query.allFinite() || !entry.tree->NearestBelow(query.data(), bound_m2, &row, squared_m2)) return false;
  *point = Eigen::Vector3f(entry.xyz[3 * size_t(row)], entry.xyz[3 * size_t(row) + 1], entry.xyz[3 * size_t(row) + 2]);
  return true;
}

bool LabeledIndex::NearestTwoBelow(ManhattanLabel label, const Eigen::Vector3f& query, float bound_m2,
                                   Eigen::Vector3f* point, float* squared_m2, float* other_m2) const {
  const PerLabel& entry = per_label_[static_cast<size_t>(label)];
  int row = -1;
  if (!query.allFinite() || !entry.tree->NearestTwoBelow(query.data(), bound_m2, &row, squared_m2, other_m2)) {
    return false;
  }
  *point = Eigen::Vector3f(entry.xyz[3 * size_t(row)], entry.xyz[3 * size_t(row) + 1], entry.xyz[3 * size_t(row) + 2]);
  return true;
}

size_t LabeledIndex::size(ManhattanLabel label) const { return per_label_[static_cast<size_t>(label)].xyz.size() / 3; }

LabeledPoints ThinToCells(const LabeledPoints& points, double cell_m) {
  std::unordered_map<uint64_t, size_t> cell_of;  // (label, ix, iy, iz) -> output index
  std::vector<Eigen::Vector3d> sums;
  std::vector<int> counts;
  LabeledPoints out;
  for (size_t i = 0; i < points.size(); ++i) {
    // 2 label bits and 20 bits per axis (cells wrap beyond +-2^19 cells: +-13 km at 2.5 cm).
    uint64_t key = static_cast<uint64_t>(points.labels[i]);
    for (int a = 0; a < 3; ++a) {
      const int64_t cell = static_cast<int64_t>(std::floor(points.points[i][a] / cell_m)) + (int64_t(1) << 19);
      key = (key << 20) | (static_cast<uint64_t>(cell) & ((uint64_t(1) << 20) - 1));
    }
    const auto [it, added] = cell_of.emplace(key, sums.size());
    if (added) {
      sums.push_back(Eigen::Vector3d::Zero());
      counts.push_back(0);
      out.labels.push_back(points.labels[i]);
    }
    sums[it->second] += points.points[i].cast<double>();
    ++counts[it->second];
  }
  for (size_t c = 0; c < sums.size(); ++c) out.points.push_back((sums[c] / counts[c]).cast<float>());
  return out;
}

Status ConstrainedIcpParams::Validate() const {
  PB_RETURN_IF_ERROR(params::RequireInRange("max_iterations", max_iterations, 1, 1000));
  PB_RETURN_IF_ERROR(params::RequireGreater("max_correspondence_m", max_correspondence_m, 0.0));
  PB_RETURN_IF_ERROR(params::RequireAtLeast("converged_translation_m", converged_translation_m, 0.0));
  PB_RETURN_IF_ERROR(params::RequireAtLeast("converged_rotation_deg", converged_rotation_deg, 0.0));
  PB_RETURN_IF_ERROR(params::RequireAtLeast("min_correspondences", min_correspondences, 3));
  PB_RETURN_IF_ERROR(params::RequireAtLeast("frame_cell_m", frame_cell_m, 0.0));
  return Status::Ok();
}

ConstrainedIcpResult ConstrainedIcp(const LabeledIndex& map, const LabeledPoints& all_points, const Pose& T_map_camera_start,
                                    const ConstrainedIcpParams& params) {
  const LabeledPoints thinned = params.frame_cell_m > 0.0 ? ThinToCells(all_points, params.frame_cell_m) : LabeledPoints();
  const LabeledPoints& frame = params.frame_cell_m > 0.0 ? thinned : all_points;
  ConstrainedIcpResult result;
  result.T_map_camera = T_map_camera_start;
  Pose T = T_map_camera_start;
  const float max_sq = float(params.max_correspondence_m * params.max_correspondence_m);
  std::vector<Eigen::Vector3d> from, to;
  from.reserve(frame.size());
  to.reserve(frame.size());
  // Each point's nearest map point (NaN: none within max_correspondence_m), where the point was when
  // it was searched, and the certified distance of every other map point of its label from there. A
  // point that has since moved by less than that gap's share keeps its nearest map point without a
  // search: the same pair as a search (margins of a relative 1e-5 over the float rounding).
  const float kNaN = std::numeric_limits<float>::quiet_NaN();
  std::vector<Eigen::Vector3f> nearest(frame.size(), Eigen::Vector3f::Constant(kNaN));
  std::vector<Eigen::Vector3f> searched_at(frame.size());
  std::vector<double> other_m(frame.size(), 0.0);
  const float bound = max_sq * (1.0f + 1e-4f) + 1e-12f;
  for (int it = 0; it < params.max_iterations; ++it) {
    from.clear();
    to.clear();
    double sum_sq = 0.0;
    const Eigen::Matrix3f R = T.linear().cast<float>();
    const Eigen::Vector3f t = T.translation().cast<float>();
    for (size_t i = 0; i < frame.size(); ++i) {
      if (frame.labels[i] == ManhattanLabel::kNone && !params.use_none) continue;
      const Eigen::Vector3f q = R * frame.points[i] + t;
      Eigen::Vector3f m = nearest[i];
      float sq = 0.0f;
      bool kept = false;
      if (!std::isnan(m.x())) {
        sq = NearestPointTree::SquaredDistance(q.data(), m.data());
        const double moved = (q - searched_at[i]).cast<double>().norm();
        kept = std::sqrt(double(sq)) * (1.0 + 1e-5) + 1e-7 < other_m[i] * (1.0 - 1e-5) - moved - 1e-7;
      }
      if (!kept) {
        float other_sq = 0.0f;
        if (!map.NearestTwoBelow(frame.labels[i], q, bound, &m, &sq, &other_sq)) {
          nearest[i].x() = kNaN;
          continue;
        }
        nearest[i] = m;
        searched_at[i] = q;
        other_m[i] = std::sqrt(double(other_sq));
      }
      if (sq > max_sq) {
        nearest[i].x() = kNaN;
        continue;
      }
      from.push_back(q.cast<double>());
      to.push_back(m.cast<double>());
      sum_sq += sq;
    }
    result.iterations = it + 1;
    result.correspondences = int(from.size());
    if (from.size() < size_t(params.min_correspondences)) {
      result.status = InvalidInput("constrained ICP: " + std::to_string(from.size()) + " same-label pairs within " +
                                   std::to_string(params.max_correspondence_m) + " m at iteration " +
                                   std::to_string(it + 1) + " (min_correspondences " +
                                   std::to_string(params.min_correspondences) + ")");
      return result;
    }
    result.rms_m = std::sqrt(sum_sq / double(from.size()));
    const Pose update = KabschUpdate(from, to);
    T = update * T;
    const double moved_deg = Eigen::AngleAxisd(update.linear()).angle() * kDegPerRad;
    if (update.translation().norm() < params.converged_translation_m && moved_deg < params.converged_rotation_deg) {
      result.converged = true;
      break;
    }
  }
  result.T_map_camera = T;
  return result;
}

}  // namespace perceptbench::p05
