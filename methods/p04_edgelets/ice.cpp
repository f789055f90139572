#include "methods/p04_edgelets/ice.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "datasets/core/check.h"
#include "methods/p04_edgelets/constellation.h"

namespace perceptbench::p04 {

Edgelet Affine::Map(const Edgelet& e) const {
  const double ux = std::cos(e.ori), uy = std::sin(e.ori);
  double ori = std::atan2(c * ux + d * uy, a * ux + b * uy);
  if (ori < 0) ori += M_PI;
  if (ori >= M_PI) ori -= M_PI;
  return {a * e.x + b * e.y + tx, c * e.x + d * e.y + ty, ori};
}

std::pair<double, double> Affine::SingularValues() const {
  // Singular values of [[a, b], [c, d]] from the eigenvalues of its Gram matrix.
  const double p = a * a + b * b + c * c + d * d;
  const double q = std::abs(Determinant());
  const double r = std::sqrt(std::max(0.0, p * p - 4 * q * q));
  return {std::sqrt((p + r) / 2), std::sqrt(std::max(0.0, (p - r) / 2))};
}

std::optional<Affine> LeastSquaresAffine(const std::vector<std::array<double, 2>>& src,
                                         const std::vector<std::array<double, 2>>& dst) {
  PB_CHECK(src.size() == dst.size());
  const size_t n = src.size();
  if (n < 3) return std::nullopt;
  double mx = 0, my = 0, mu = 0, mv = 0;
  for (size_t i = 0; i < n; ++i) {
    mx += src[i][0], my += src[i][1], mu += dst[i][0], mv += dst[i][1];
  }
  mx /= n, my /= n, mu /= n, mv /= n;
  double sxx = 0, sxy = 0, syy = 0, sux = 0, suy = 0, svx = 0, svy = 0;
  for (size_t i = 0; i < n; ++i) {
    const double x = src[i][0] - mx, y = src[i][1] - my, u = dst[i][0] - mu, v = dst[i][1] - mv;
    sxx += x * x, sxy += x * y, syy += y * y;
    sux += u * x, suy += u * y, svx += v * x, svy += v * y;
  }
  // Smallest eigenvalue of the scatter matrix = n x (RMS spread across the principal line)^2.
  const double half_trace = (sxx + syy) / 2;
  const double min_eig = half_trace - std::sqrt(std::max(0.0, half_trace * half_trace - (sxx * syy - sxy * sxy)));
  if (!(min_eig > n * 1e-6)) return std::nullopt;
  const double det = sxx * syy - sxy * sxy;
  Affine h;
  h.a = (sux * syy - suy * sxy) / det;
  h.b = (suy * sxx - sux * sxy) / det;
  h.c = (svx * syy - svy * sxy) / det;
  h.d = (svy * sxx - svx * sxy) / det;
  h.tx = mu - h.a * mx - h.b * my;
  h.ty = mv - h.c * mx - h.d * my;
  return h;
}

double EdgeletDistance(const Edgelet& a, const Edgelet& b, double lambda) {
  return std::hypot(a.x - b.x, a.y - b.y) + lambda * std::abs(WrapHalfPi(a.ori - b.ori));
}

EdgeletGrid::EdgeletGrid(const std::vector<Edgelet>& edgelets, double cell_px) : edgelets_(edgelets), cell_px_(cell_px) {
  PB_CHECK(cell_px > 0);
  if (edgelets_.empty()) return;
  double x1 = edgelets_[0].x, y1 = edgelets_[0].y;
  x0_ = x1, y0_ = y1;
  for (const Edgelet& e : edgelets_) {
    x0_ = std::min(x0_, e.x), y0_ = std::min(y0_, e.y), x1 = std::max(x1, e.x), y1 = std::max(y1, e.y);
  }
  cols_ = int((x1 - x0_) / cell_px_) + 1;
  rows_ = int((y1 - y0_) / cell_px_) + 1;
  cells_.assign(size_t(cols_) * size_t(rows_), {});
  for (size_t j = 0; j < edgelets_.size(); ++j) {
    const int cx = int((edgelets_[j].x - x0_) / cell_px_), cy = int((edgelets_[j].y - y0_) / cell_px_);
    cells_[size_t(cy) * size_t(cols_) + size_t(cx)].push_back(int(j));
  }
}

int EdgeletGrid::Closest(const Edgelet& e, double lambda, double beta, const std::vector<char>* removed,
                         double* distance) const {
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  if (!cells_.empty() && std::isfinite(e.x) && std::isfinite(e.y)) {
    // Eq. 2 is at least the position distance, so only cells within beta can hold a match.
    const int cx0 = std::max(0, int(std::floor((e.x - beta - x0_) / cell_px_)));
    const int cx1 = std::min(cols_ - 1, int(std::floor((e.x + beta - x0_) / cell_px_)));
    const int cy0 = std::max(0, int(std::floor((e.y - beta - y0_) / cell_px_)));
    const int cy1 = std::min(rows_ - 1, int(std::floor((e.y + beta - y0_) / cell_px_)));
    for (int cy = cy0; cy <= cy1; ++cy) {
      for (int cx = cx0; cx <= cx1; ++cx) {
        for (int j : cells_[size_t(cy) * size_t(cols_) + size_t(cx)]) {
          if (removed != nullptr && (*removed)[size_t(j)]) continue;
          const double d = EdgeletDistance(e, edgelets_[size_t(j)], lambda);
          if (d < best_d || (d == best_d && j < best)) best_d = d, best = j;
        }
      }
    }
  }
  if (!(best_d < beta)) {
    if (distance != nullptr) *distance = beta;
    return -1;
  }
  if (distance != nullptr) *distance = best_d;
  return best;
}

double DetectionCost(const std::vector<int>& match, const std::vector<double>& distance, const IceSettings& s) {
  PB_CHECK(match.size() == distance.size());
  if (match.empty()) return s.beta;
  double sum = 0;
  std::vector<int> matched;
  for (size_t i = 0; i < match.size(); ++i) {
    sum += match[i] < 0 ? s.beta : std::min(distance[i], s.beta);
    if (match[i] >= 0) matched.push_back(match[i]);
  }
  double ratio = 1;
  if (!matched.empty()) {
    const size_t count = matched.size();
    std::sort(matched.begin(), matched.end());
    const size_t distinct = size_t(std::unique(matched.begin(), matched.end()) - matched.begin());
    ratio = s.ratio == CostRatio::kDistinctOverMatched ? double(distinct) / count : double(count) / distinct;
  }
  return sum / match.size() * ratio;
}

namespace {

void Correspond(const std::vector<Edgelet>& view, const EdgeletGrid& grid, const Affine& H, const IceSettings& s,
                const std::vector<char>* removed, IceResult* r) {
  r->match.assign(view.size(), -1);
  r->distance.assign(view.size(), s.beta);
  for (size_t i = 0; i < view.size(); ++i) {
    r->match[i] = grid.Closest(H.Map(view[i]), s.lambda, s.beta, removed, &r->distance[i]);
  }
}

}  // namespace

IceResult RefineIce(const std::vector<Edgelet>& view, const EdgeletGrid& grid, const Affine& H0, const IceSettings& s,
                    const std::vector<char>* removed) {
  IceResult r;
  r.H = H0;
  for (int step = 0; step < s.steps; ++step) {
    Correspond(view, grid, r.H, s, removed, &r);
    std::vector<std::array<double, 2>> src, dst;
    for (size_t i = 0; i < view.size(); ++i) {
      if (r.match[i] < 0) continue;
      const Edgelet& t = grid.edgelets()[size_t(r.match[i])];
      src.push_back({view[i].x, view[i].y});
      dst.push_back({t.x, t.y});
    }
    const std::optional<Affine> fit = LeastSquaresAffine(src, dst);
    if (!fit) break;
    ++r.steps;
    double moved = 0;
    for (const Edgelet& e : view) {
      const Edgelet p = r.H.Map(e), q = fit->Map(e);
      moved = std::max(moved, std::hypot(p.x - q.x, p.y - q.y));
    }
    r.H = *fit;
    if (moved < 1e-3) break;
  }
  Correspond(view, grid, r.H, s, removed, &r);
  r.cost = DetectionCost(r.match, r.distance, s);
  return r;
}

}  // namespace perceptbench::p04
