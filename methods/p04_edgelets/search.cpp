#include "methods/p04_edgelets/search.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <random>

#include "datasets/core/check.h"
#include "methods/p04_edgelets/constellation.h"

namespace perceptbench::p04 {

namespace {

// True when t lies within eps of the ray from o along `direction` (both_ways: or its opposite), at least
// min_step_px away.
bool InWedge(const Edgelet& o, const Edgelet& t, double rx, double ry, double tan_eps, double min_sq, bool both_ways) {
  const double dx = t.x - o.x, dy = t.y - o.y;
  const double dot = dx * rx + dy * ry, cross = dx * ry - dy * rx;
  const double sq = dx * dx + dy * dy;
  if (sq < min_sq || sq == 0) return false;
  return std::abs(cross) < tan_eps * (both_ways ? std::abs(dot) : dot);
}

// The values of appending edgelet j to chain: phi (orientation change) and delta (the new vector's length
// over the previous one's; 1 for the first pair).
void StepValues(const std::vector<Edgelet>& test, const std::vector<int>& chain, int j, double* phi, double* delta) {
  const Edgelet& last = test[size_t(chain.back())];
  const Edgelet& next = test[size_t(j)];
  *phi = next.ori - last.ori;
  *delta = 1;
  if (chain.size() >= 2) {
    const Edgelet& before = test[size_t(chain[chain.size() - 2])];
    *delta = std::hypot(next.x - last.x, next.y - last.y) / std::hypot(last.x - before.x, last.y - before.y);
  }
}

// The keys of chain + j from `keys` (those of chain; {0} for one edgelet), soft-binned, kept when in the
// library: the prefix set, or the table when j completes the path. Sorted, distinct.
void ExtendKeys(const std::vector<Edgelet>& test, const std::vector<int>& chain, const std::vector<uint64_t>& keys,
                int j, const PathLibrary& lib, const KeyCodec& codec, double margin, std::vector<uint64_t>* out) {
  const bool last = int(chain.size()) + 1 == lib.path.size();
  double phi = 0, delta = 1;
  StepValues(test, chain, j, &phi, &delta);
  std::vector<uint64_t> raw;
  for (uint64_t key : keys) codec.ExtendSoft(key, int(chain.size()), phi, delta, margin, &raw);
  out->clear();
  for (uint64_t k : raw) {
    if (last ? lib.table.count(k) > 0 : lib.prefixes.count(k) > 0) out->push_back(k);
  }
  std::sort(out->begin(), out->end());
  out->erase(std::unique(out->begin(), out->end()), out->end());
}

}  // namespace

std::vector<int> WedgeCandidates(const std::vector<Edgelet>& test, int from, double direction, double eps,
                                 double min_step_px, bool both_ways, const std::vector<char>& skip) {
  const double rx = std::cos(direction), ry = std::sin(direction), tan_eps = std::tan(eps);
  const double min_sq = min_step_px * min_step_px;
  const Edgelet& o = test[size_t(from)];
  std::vector<std::pair<double, int>> found;
  for (size_t j = 0; j < test.size(); ++j) {
    if (skip[j] || int(j) == from) continue;
    if (!InWedge(o, test[j], rx, ry, tan_eps, min_sq, both_ways)) continue;
    const double dx = test[j].x - o.x, dy = test[j].y - o.y;
    found.push_back({dx * dx + dy * dy, int(j)});
  }
  std::sort(found.begin(), found.end());
  std::vector<int> out;
  for (const auto& f : found) out.push_back(f.second);
  return out;
}

WedgeIndex::WedgeIndex(const std::vector<Edgelet>& test, double cell_px) : test_(test), cell_px_(cell_px) {
  PB_CHECK(cell_px > 0);
  if (test.empty()) return;
  x0_ = x1_ = test[0].x, y0_ = y1_ = test[0].y;
  for (const Edgelet& e : test) {
    x0_ = std::min(x0_, e.x), x1_ = std::max(x1_, e.x), y0_ = std::min(y0_, e.y), y1_ = std::max(y1_, e.y);
  }
  cols_ = int((x1_ - x0_) / cell_px) + 1, rows_ = int((y1_ - y0_) / cell_px) + 1;
  std::vector<int> cell_of(test.size());
  cell_start_.assign(size_t(cols_) * rows_ + 1, 0);
  for (size_t j = 0; j < test.size(); ++j) {
    const int cx = std::min(cols_ - 1, int((test[j].x - x0_) / cell_px));
    const int cy = std::min(rows_ - 1, int((test[j].y - y0_) / cell_px));
    cell_of[j] = cy * cols_ + cx;
    ++cell_start_[size_t(cell_of[j]) + 1];
  }
  for (size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  items_.resize(test.size());
  std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (size_t j = 0; j < test.size(); ++j) items_[size_t(fill[size_t(cell_of[j])]++)] = int(j);
  visited_.assign(size_t(cols_) * rows_, 0);
}

void WedgeIndex::MarkCone(const Edgelet& o, double rx, double ry, double tan_eps) const {
  // Every edgelet lies within `reach` of o, so its distance along the ray (dot) is below it too.
  const double reach = std::hypot(std::max(std::abs(x0_ - o.x), std::abs(x1_ - o.x)),
                                  std::max(std::abs(y0_ - o.y), std::abs(y1_ - o.y)));
  const double nx = -ry * tan_eps, ny = rx * tan_eps;  // the cone's half-width per unit of dot
  const double slack = 1e-6;                           // px: rounding at a trapezoid's edge
  for (double s = 0; s <= reach; s += cell_px_) {
    const double s1 = s + cell_px_;
    // The cone between dot = s and s1: the trapezoid of these four corners; its box of cells.
    const double xs[4] = {o.x + s * rx + s * nx, o.x + s * rx - s * nx, o.x + s1 * rx + s1 * nx, o.x + s1 * rx - s1 * nx};
    const double ys[4] = {o.y + s * ry + s * ny, o.y + s * ry - s * ny, o.y + s1 * ry + s1 * ny, o.y + s1 * ry - s1 * ny};
    const double bx0 = *std::min_element(xs, xs + 4) - slack, bx1 = *std::max_element(xs, xs + 4) + slack;
    const double by0 = *std::min_element(ys, ys + 4) - slack, by1 = *std::max_element(ys, ys + 4) + slack;
    if (bx1 < x0_ || by1 < y0_ || bx0 > x1_ || by0 > y1_) continue;
    const int c0 = std::max(0, int(std::floor((bx0 - x0_) / cell_px_)));
    const int c1 = std::min(cols_ - 1, int(std::floor((bx1 - x0_) / cell_px_)));
    const int r0 = std::max(0, int(std::floor((by0 - y0_) / cell_px_)));
    const int r1 = std::min(rows_ - 1, int(std::floor((by1 - y0_) / cell_px_)));
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c) {
        const int cell = r * cols_ + c;
        if (visited_[size_t(cell)] == stamp_) continue;
        visited_[size_t(cell)] = stamp_;
        cells_.push_back(cell);
      }
    }
  }
}

std::vector<int> WedgeIndex::Candidates(int from, double direction, double eps, double min_step_px, bool both_ways,
                                        const std::vector<char>& skip) const {
  PB_CHECK(eps < M_PI / 2);
  if (test_.empty()) return {};
  const double rx = std::cos(direction), ry = std::sin(direction), tan_eps = std::tan(eps);
  const double min_sq = min_step_px * min_step_px;
  const Edgelet& o = test_[size_t(from)];
  if (++stamp_ == 0) std::fill(visited_.begin(), visited_.end(), 0), stamp_ = 1;
  cells_.clear();
  MarkCone(o, rx, ry, tan_eps);
  if (both_ways) MarkCone(o, -rx, -ry, tan_eps);
  std::vector<std::pair<double, int>> found;
  for (int cell : cells_) {
    for (int k = cell_start_[size_t(cell)]; k < cell_start_[size_t(cell) + 1]; ++k) {
      const int j = items_[size_t(k)];
      if (skip[size_t(j)] || j == from) continue;
      if (!InWedge(o, test_[size_t(j)], rx, ry, tan_eps, min_sq, both_ways)) continue;
      const double dx = test_[size_t(j)].x - o.x, dy = test_[size_t(j)].y - o.y;
      found.push_back({dx * dx + dy * dy, j});
    }
  }
  std::sort(found.begin(), found.end());
  std::vector<int> out;
  out.reserve(found.size());
  for (const auto& f : found) out.push_back(f.second);
  return out;
}

std::vector<uint64_t> ChainKeys(const std::vector<Edgelet>& test, const std::vector<int>& tuple, const PathLibrary& lib,
                                const KeyCodec& codec, double bin_margin) {
  PB_CHECK(tuple.size() >= 2 && int(tuple.size()) <= lib.path.size());
  std::vector<uint64_t> keys = {0}, next;
  std::vector<int> chain = {tuple[0]};
  for (size_t q = 1; q < tuple.size(); ++q) {
    ExtendKeys(test, chain, keys, tuple[q], lib, codec, bin_margin, &next);
    if (next.empty()) return {};
    keys.swap(next);
    chain.push_back(tuple[q]);
  }
  return keys;
}

bool FollowsPath(const std::vector<Edgelet>& test, const std::vector<int>& tuple, const FixedPath& path, double eps,
                 double min_step_px) {
  PB_CHECK(int(tuple.size()) == path.size());
  const double tan_eps = std::tan(eps), min_sq = min_step_px * min_step_px;
  const Edgelet& e1 = test[size_t(tuple[0])];
  double direction = e1.ori + path.angles[0];
  if (!InWedge(e1, test[size_t(tuple[1])], std::cos(direction), std::sin(direction), tan_eps, min_sq, true)) {
    return false;
  }
  for (size_t q = 2; q < tuple.size(); ++q) {
    const Edgelet& a = test[size_t(tuple[q - 2])];
    const Edgelet& b = test[size_t(tuple[q - 1])];
    direction = std::atan2(b.y - a.y, b.x - a.x) + path.angles[q - 1];
    if (!InWedge(b, test[size_t(tuple[q])], std::cos(direction), std::sin(direction), tan_eps, min_sq, false)) {
      return false;
    }
  }
  return true;
}

namespace {

using Clock = std::chrono::steady_clock;

// Cells of the wedge queries' grid, px (speed only: the lists do not depend on it): the fastest of 20 / 32 / 48 / 64 on
// p04_edgelets_bench's FLD Detect (34.5 / 31.5 / 29.4 / 28.8 ms CPU on the loaded machine).
constexpr double kWedgeCellPx = 64;

class Search {
 public:
  Search(const std::vector<Edgelet>& test, const std::vector<PathLibrary>& libraries,
         const std::vector<ViewModel>& views, const SearchSettings& s, Rng& rng, SearchTrace* trace)
      : test_(test), libraries_(libraries), views_(views), s_(s), rng_(rng), trace_(trace),
        codec_(s.phi_bin_rad, s.log_delta_bin),
        grid_(test, s.ice.beta), wedges_(test, kWedgeCellPx), removed_(test.size(), 0), start_(Clock::now()) {}

  SearchOutcome Run() {
    std::vector<std::vector<int>> orders(libraries_.size());
    for (std::vector<int>& order : orders) {
      order.resize(test_.size());
      std::iota(order.begin(), order.end(), 0);
      std::shuffle(order.begin(), order.end(), rng_);
    }
    for (size_t pos = 0; pos < test_.size(); ++pos) {
      for (size_t k = 0; k < libraries_.size(); ++k) {
        if (!TryStart(k, orders[k][pos])) return std::move(out_);
      }
    }
    return std::move(out_);
  }

 private:
  double ElapsedMs() const { return std::chrono::duration<double, std::milli>(Clock::now() - start_).count(); }

  bool BudgetLeft() {
    if (s_.max_pairs > 0 && out_.stats.pairs_tried >= s_.max_pairs) return false;
    if (s_.time_budget_ms > 0 && ElapsedMs() >= s_.time_budget_ms) return false;
    return true;
  }

  // Tries every theta0 partner of start edgelet i along path k; false when the budget is spent.
  bool TryStart(size_t k, int i) {
    if (out_.stats.stopped) return false;
    if (removed_[size_t(i)]) return true;
    const FixedPath& path = libraries_[k].path;
    std::vector<int> partners =
        wedges_.Candidates(i, test_[size_t(i)].ori + path.angles[0], s_.eps, s_.min_step_px, /*both_ways=*/true, removed_);
    std::shuffle(partners.begin(), partners.end(), rng_);
    for (int j : partners) {
      if (out_.stats.stopped) return false;
      if (!BudgetLeft()) {
        out_.stats.budget_spent = true;
        return false;
      }
      if (removed_[size_t(i)]) return true;
      if (removed_[size_t(j)]) continue;
      ++out_.stats.pairs_tried;
      TryPair(k, i, j);
    }
    return true;
  }

  void TryPair(size_t k, int i, int j) {
    const PathLibrary& lib = libraries_[k];
    const int n = lib.path.size();
    std::vector<int> chain = {i};
    TriedPair* traced = nullptr;
    if (trace_ != nullptr) {
      trace_->pairs.push_back({int(k), {i, j}, 1});
      traced = &trace_->pairs.back();
    }
    std::vector<uint64_t> keys, next;
    ExtendKeys(test_, chain, {0}, j, lib, codec_, s_.bin_margin, &keys);
    if (keys.empty()) {
      ++out_.stats.prefix_stops;
      return;
    }
    chain.push_back(j);
    if (traced != nullptr) traced->accepted = 2;
    // While the chain grows its edgelets count as removed (no edgelet twice in a chain); they are back before
    // Verify and on every return (none of them was removed before).
    removed_[size_t(i)] = removed_[size_t(j)] = 1;
    auto restore = [&] {
      for (int c : chain) removed_[size_t(c)] = 0;
    };
    while (int(chain.size()) < n) {
      const Edgelet& a = test_[size_t(chain[chain.size() - 2])];
      const Edgelet& b = test_[size_t(chain.back())];
      const double direction = std::atan2(b.y - a.y, b.x - a.x) + lib.path.angles[chain.size() - 1];
      int chosen = -1;
      for (int c : wedges_.Candidates(chain.back(), direction, s_.eps, s_.min_step_px, false, removed_)) {
        ExtendKeys(test_, chain, keys, c, lib, codec_, s_.bin_margin, &next);
        if (!next.empty()) {
          chosen = c;
          break;
        }
        if (s_.step_choice == StepChoice::kNearest) {
          if (traced != nullptr) traced->tuple.push_back(c);
          break;
        }
      }
      if (chosen < 0) {
        restore();
        ++out_.stats.prefix_stops;
        return;
      }
      chain.push_back(chosen);
      removed_[size_t(chosen)] = 1;
      keys.swap(next);
      ++out_.stats.extensions;
      if (traced != nullptr) traced->tuple.push_back(chosen), traced->accepted = int(chain.size());
    }
    restore();
    ++out_.stats.full_matches;
    Verify(int(k), chain, keys);
  }

  // True when H is a plausible view-to-image map: orientation kept, scale and anisotropy in range.
  bool Plausible(const Affine& H) const {
    if (!(H.Determinant() > 0)) return false;
    const auto [s1, s2] = H.SingularValues();
    const double scale = std::sqrt(s1 * s2);
    return scale >= s_.min_scale && scale <= s_.max_scale && s1 <= s_.max_anisotropy * s2;
  }

  // Verifies library entries of the chain's keys and keeps the cheapest. Which entries, when the keys hold
  // more than max_entries_per_key: an even stride over them in key order (kStride), or those whose tuple
  // the least-squares affine takes closest to the chain (kFit, RMS over the n edgelets).
  void Verify(int k, const std::vector<int>& chain, const std::vector<uint64_t>& keys) {
    const PathLibrary& lib = libraries_[size_t(k)];
    struct Fitted {
      const LibraryEntry* entry;
      Affine H;
      double rms;
    };
    std::vector<const LibraryEntry*> entries;
    for (uint64_t key : keys) {
      for (const LibraryEntry& entry : lib.table.at(key)) entries.push_back(&entry);
    }
    std::vector<std::array<double, 2>> src(chain.size()), dst(chain.size());
    for (size_t q = 0; q < chain.size(); ++q) dst[q] = {test_[size_t(chain[q])].x, test_[size_t(chain[q])].y};
    // The plausible least-squares fit of an entry's tuple to the chain, with its RMS residual (px).
    auto fit = [&](const LibraryEntry* entry) -> std::optional<Fitted> {
      const ViewModel& view = views_[size_t(entry->view)];
      for (size_t q = 0; q < chain.size(); ++q) {
        const Edgelet& v = view.edgelets[size_t(lib.TupleOf(*entry)[q])];
        src[q] = {v.x, v.y};
      }
      const std::optional<Affine> H = LeastSquaresAffine(src, dst);
      if (!H || !Plausible(*H)) return std::nullopt;
      double sq = 0;
      for (size_t q = 0; q < chain.size(); ++q) {
        const Edgelet m = H->Map({src[q][0], src[q][1], 0});
        sq += (m.x - dst[q][0]) * (m.x - dst[q][0]) + (m.y - dst[q][1]) * (m.y - dst[q][1]);
      }
      return Fitted{entry, *H, std::sqrt(sq / chain.size())};
    };
    const size_t count = std::min(entries.size(), size_t(s_.max_entries_per_key));
    std::vector<Fitted> chosen;
    if (s_.verify_order == VerifyOrder::kFit) {
      for (const LibraryEntry* e : entries) {
        if (auto f = fit(e)) chosen.push_back(*f);
      }
      std::stable_sort(chosen.begin(), chosen.end(), [](const Fitted& a, const Fitted& b) { return a.rms < b.rms; });
      if (chosen.size() > count) chosen.resize(count);
    } else {
      for (size_t e = 0; e < count; ++e) {
        if (auto f = fit(entries[e * entries.size() / count])) chosen.push_back(*f);
      }
    }
    bool have = false;
    FrameMatch best;
    std::vector<int> best_match;
    for (const Fitted& f : chosen) {
      const LibraryEntry& entry = *f.entry;
      const ViewModel& view = views_[size_t(entry.view)];
      const Affine* H = &f.H;
      ++out_.stats.verified;
      IceResult r = RefineIce(view.edgelets, grid_, *H, s_.ice, &removed_);
      if (!Plausible(r.H)) continue;
      if (trace_ != nullptr) trace_->candidates.push_back({k, entry.view, r.H, r.cost});
      if (!have || r.cost < best.cost) {
        have = true;
        best.view = entry.view, best.H = r.H, best.cost = r.cost;
        best_match = std::move(r.match);
      }
    }
    if (!have || !(best.cost < s_.alpha)) return;
    for (size_t q = 0; q < best_match.size(); ++q) {
      if (best_match[q] < 0) continue;
      best.explained.push_back(best_match[q]);
      best.matched_view.push_back(int(q));
    }
    std::sort(best.explained.begin(), best.explained.end());
    best.explained.erase(std::unique(best.explained.begin(), best.explained.end()), best.explained.end());
    if (s_.greedy_removal) {
      for (int m : best.explained) removed_[size_t(m)] = 1;
    }
    best.pairs_tried = out_.stats.pairs_tried, best.search_ms = ElapsedMs();
    out_.matches.push_back(std::move(best));
    if (s_.stop_after && s_.stop_after(out_.matches.back())) out_.stats.stopped = true;
  }

  const std::vector<Edgelet>& test_;
  const std::vector<PathLibrary>& libraries_;
  const std::vector<ViewModel>& views_;
  const SearchSettings& s_;
  Rng& rng_;
  SearchTrace* trace_;
  KeyCodec codec_;
  EdgeletGrid grid_;
  WedgeIndex wedges_;
  std::vector<char> removed_;
  Clock::time_point start_;
  SearchOutcome out_;
};

}  // namespace

SearchOutcome SearchFrame(const std::vector<Edgelet>& test, const std::vector<PathLibrary>& libraries,
                          const std::vector<ViewModel>& views, const SearchSettings& settings, Rng& rng,
                          SearchTrace* trace) {
  return Search(test, libraries, views, settings, rng, trace).Run();
}

}  // namespace perceptbench::p04
