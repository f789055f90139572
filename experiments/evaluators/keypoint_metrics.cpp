#include "experiments/evaluators/keypoint_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <tuple>

#include "datasets/core/check.h"

namespace perceptbench::evaluators {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The common part and the mapped positions of a's keypoints.
struct Mapped {
  std::vector<std::optional<ImagePoint>> a_in_b;
  std::vector<bool> b_seen_in_a;
  int num_common_a = 0, num_common_b = 0;
};

Result<Mapped> MapKeypoints(const std::vector<ImagePoint>& a, const std::vector<ImagePoint>& b,
                            const CorrespondenceFunction& a_to_b, const CorrespondenceFunction& b_to_a,
                            const KeypointMatchParams& params) {
  if (!(params.max_distance_px > 0) || !std::isfinite(params.max_distance_px)) {
    return InvalidInput("max_distance_px: must be > 0 (got " + std::to_string(params.max_distance_px) + ")");
  }
  for (const auto* points : {&a, &b}) {
    for (size_t i = 0; i < points->size(); ++i) {
      if (!std::isfinite((*points)[i].u) || !std::isfinite((*points)[i].v)) {
        return InvalidInput(std::string(points == &a ? "a" : "b") + " keypoint " + std::to_string(i) +
                            ": position not finite");
      }
    }
  }
  Mapped m;
  for (const ImagePoint& p : a) {
    m.a_in_b.push_back(a_to_b(p));
    m.num_common_a += m.a_in_b.back().has_value() ? 1 : 0;
  }
  for (const ImagePoint& p : b) {
    m.b_seen_in_a.push_back(b_to_a(p).has_value());
    m.num_common_b += m.b_seen_in_a.back() ? 1 : 0;
  }
  return m;
}

// Distance from a_i's image in b to b_j, or +inf when either is outside the common part.
double PairDistance(const Mapped& m, const std::vector<ImagePoint>& b, int i, int j) {
  if (!m.a_in_b[i].has_value() || !m.b_seen_in_a[j]) return std::numeric_limits<double>::infinity();
  return std::hypot(m.a_in_b[i]->u - b[j].u, m.a_in_b[i]->v - b[j].v);
}

Status CheckMatches(const std::vector<DescriptorMatch>& matches, size_t na, size_t nb) {
  for (size_t k = 0; k < matches.size(); ++k) {
    const DescriptorMatch& match = matches[k];
    if (match.a < 0 || static_cast<size_t>(match.a) >= na || match.b < 0 || static_cast<size_t>(match.b) >= nb) {
      return InvalidInput("match " + std::to_string(k) + ": keypoint index out of range (" + std::to_string(match.a) +
                          ", " + std::to_string(match.b) + ")");
    }
    if (!std::isfinite(match.distance)) return InvalidInput("match " + std::to_string(k) + ": distance not finite");
  }
  return Status::Ok();
}

}  // namespace

DenseCorrespondenceMap::DenseCorrespondenceMap(int width, int height)
    : width_(width), height_(height), u_b_(size_t(width) * height, kNaN), v_b_(size_t(width) * height, kNaN) {
  PB_CHECK(width >= 0 && height >= 0);
}

void DenseCorrespondenceMap::Set(int u, int v, const ImagePoint& in_b) {
  PB_CHECK(u >= 0 && u < width_ && v >= 0 && v < height_) << "DenseCorrespondenceMap::Set(" << u << ", " << v << ")";
  u_b_[size_t(v) * width_ + u] = in_b.u;
  v_b_[size_t(v) * width_ + u] = in_b.v;
}

std::optional<ImagePoint> DenseCorrespondenceMap::At(int u, int v) const {
  if (u < 0 || u >= width_ || v < 0 || v >= height_) return std::nullopt;
  const size_t i = size_t(v) * width_ + u;
  if (std::isnan(u_b_[i])) return std::nullopt;
  return ImagePoint{u_b_[i], v_b_[i]};
}

std::optional<ImagePoint> DenseCorrespondenceMap::operator()(const ImagePoint& in_a) const {
  if (!std::isfinite(in_a.u) || !std::isfinite(in_a.v)) return std::nullopt;
  const int u0 = static_cast<int>(std::floor(in_a.u)), v0 = static_cast<int>(std::floor(in_a.v));
  const auto p00 = At(u0, v0), p10 = At(u0 + 1, v0), p01 = At(u0, v0 + 1), p11 = At(u0 + 1, v0 + 1);
  if (p00 && p10 && p01 && p11) {
    const double fu = in_a.u - u0, fv = in_a.v - v0;
    const auto lerp = [&](double q00, double q10, double q01, double q11) {
      return (1 - fv) * ((1 - fu) * q00 + fu * q10) + fv * ((1 - fu) * q01 + fu * q11);
    };
    return ImagePoint{lerp(p00->u, p10->u, p01->u, p11->u), lerp(p00->v, p10->v, p01->v, p11->v)};
  }
  return At(static_cast<int>(std::lround(in_a.u)), static_cast<int>(std::lround(in_a.v)));
}

CorrespondenceFunction DenseCorrespondenceMap::AsFunction() const {
  auto map = std::make_shared<const DenseCorrespondenceMap>(*this);
  return [map](const ImagePoint& p) { return (*map)(p); };
}

Result<Repeatability> KeypointRepeatability(const std::vector<ImagePoint>& a, const std::vector<ImagePoint>& b,
                                            const CorrespondenceFunction& a_to_b,
                                            const CorrespondenceFunction& b_to_a,
                                            const KeypointMatchParams& params) {
  PB_ASSIGN_OR_RETURN(const Mapped m, MapKeypoints(a, b, a_to_b, b_to_a, params));
  std::vector<std::tuple<double, int, int>> pairs;  // (distance, i, j)
  for (int i = 0; i < static_cast<int>(a.size()); ++i) {
    for (int j = 0; j < static_cast<int>(b.size()); ++j) {
      const double d = PairDistance(m, b, i, j);
      if (d <= params.max_distance_px) pairs.emplace_back(d, i, j);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  Repeatability out;
  out.num_common_a = m.num_common_a;
  out.num_common_b = m.num_common_b;
  std::vector<bool> used_a(a.size(), false), used_b(b.size(), false);
  for (const auto& [d, i, j] : pairs) {
    if (used_a[i] || used_b[j]) continue;
    used_a[i] = used_b[j] = true;
    out.correspondences.emplace_back(i, j);
  }
  const int denominator = std::min(m.num_common_a, m.num_common_b);
  out.undefined = denominator == 0;
  out.repeatability = out.undefined ? kNaN : static_cast<double>(out.correspondences.size()) / denominator;
  return out;
}

Result<double> MatchingScore(const std::vector<ImagePoint>& a, const std::vector<ImagePoint>& b,
                             const std::vector<DescriptorMatch>& matches, const CorrespondenceFunction& a_to_b,
                             const CorrespondenceFunction& b_to_a, const KeypointMatchParams& params) {
  PB_RETURN_IF_ERROR(CheckMatches(matches, a.size(), b.size()));
  PB_ASSIGN_OR_RETURN(const Mapped m, MapKeypoints(a, b, a_to_b, b_to_a, params));
  const int denominator = std::min(m.num_common_a, m.num_common_b);
  if (denominator == 0) return kNaN;
  int correct = 0;
  for (const DescriptorMatch& match : matches) {
    correct += PairDistance(m, b, match.a, match.b) <= params.max_distance_px ? 1 : 0;
  }
  return static_cast<double>(correct) / denominator;
}

Result<std::vector<RecallPrecisionPoint>> RecallVsOneMinusPrecision(
    const std::vector<ImagePoint>& a, const std::vector<ImagePoint>& b, const std::vector<DescriptorMatch>& matches,
    const CorrespondenceFunction& a_to_b, const CorrespondenceFunction& b_to_a, const KeypointMatchParams& params) {
  PB_RETURN_IF_ERROR(CheckMatches(matches, a.size(), b.size()));
  PB_ASSIGN_OR_RETURN(const Repeatability rep, KeypointRepeatability(a, b, a_to_b, b_to_a, params));
  if (rep.correspondences.empty()) {
    return InvalidInput("RecallVsOneMinusPrecision: no correspondences (recall undefined)");
  }
  PB_ASSIGN_OR_RETURN(const Mapped m, MapKeypoints(a, b, a_to_b, b_to_a, params));
  std::vector<DescriptorMatch> sorted = matches;
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const DescriptorMatch& x, const DescriptorMatch& y) { return x.distance < y.distance; });
  std::vector<RecallPrecisionPoint> curve;
  int correct = 0, wrong = 0;
  for (size_t k = 0; k < sorted.size(); ++k) {
    (PairDistance(m, b, sorted[k].a, sorted[k].b) <= params.max_distance_px ? correct : wrong) += 1;
    if (k + 1 < sorted.size() && sorted[k + 1].distance == sorted[k].distance) continue;
    RecallPrecisionPoint point;
    point.max_distance = sorted[k].distance;
    point.correct = correct;
    point.wrong = wrong;
    point.recall = static_cast<double>(correct) / static_cast<double>(rep.correspondences.size());
    point.one_minus_precision = static_cast<double>(wrong) / (correct + wrong);
    curve.push_back(point);
  }
  return curve;
}

}  // namespace perceptbench::evaluators
