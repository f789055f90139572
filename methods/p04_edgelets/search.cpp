#include "methods/p04_edgelets/search.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <random>

#include "methods/p04_edgelets/constellation.h"

namespace perceptbench::p04 {

std::vector<int> WedgeCandidates(const std::vector<Edgelet>& test, int from, double direction, double eps,
                                 double min_step_px, bool both_ways, const std::vector<char>& skip) {
  const double rx = std::cos(direction), ry = std::sin(direction), tan_eps = std::tan(eps);
  const double min_sq = min_step_px * min_step_px;
  const Edgelet& o = test[size_t(from)];
  std::vector<std::pair<double, int>> found;
  for (size_t j = 0; j < test.size(); ++j) {
    if (skip[j] || int(j) == from) continue;
    const double dx = test[j].x - o.x, dy = test[j].y - o.y;
    const double dot = dx * rx + dy * ry, cross = dx * ry - dy * rx;
    const double sq = dx * dx + dy * dy;
    if (sq < min_sq || sq == 0) continue;
    if (std::abs(cross) < tan_eps * (both_ways ? std::abs(dot) : dot)) found.push_back({sq, int(j)});
  }
  std::sort(found.begin(), found.end());
  std::vector<int> out;
  for (const auto& f : found) out.push_back(f.second);
  return out;
}

namespace {

using Clock = std::chrono::steady_clock;

class Search {
 public:
  Search(const std::vector<Edgelet>& test, const std::vector<PathLibrary>& libraries,
         const std::vector<ViewModel>& views, const SearchSettings& s, Rng& rng)
      : test_(test), libraries_(libraries), views_(views), s_(s), rng_(rng), codec_(s.phi_bin_rad, s.log_delta_bin),
        grid_(test, s.ice.beta), removed_(test.size(), 0), start_(Clock::now()) {}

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
    std::vector<int> partners = WedgeCandidates(test_, i, test_[size_t(i)].ori + path.angles[0], s_.eps,
                                                s_.min_step_px, /*both_ways=*/true, removed_);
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

  // The key of chain + j (chain has k edgelets, prefix its key).
  uint64_t ExtendKey(const std::vector<int>& chain, uint64_t prefix, int j) const {
    const Edgelet& last = test_[size_t(chain.back())];
    const Edgelet& next = test_[size_t(j)];
    const double length = std::hypot(next.x - last.x, next.y - last.y);
    double delta = 1;
    if (chain.size() >= 2) {
      const Edgelet& before = test_[size_t(chain[chain.size() - 2])];
      delta = length / std::hypot(last.x - before.x, last.y - before.y);
    }
    return codec_.Extend(prefix, int(chain.size()), next.ori - last.ori, delta);
  }

  void TryPair(size_t k, int i, int j) {
    const PathLibrary& lib = libraries_[k];
    const int n = lib.path.size();
    std::vector<int> chain = {i};
    uint64_t key = ExtendKey(chain, 0, j);
    if (!lib.prefixes.count(key)) {
      ++out_.stats.prefix_stops;
      return;
    }
    chain.push_back(j);
    std::vector<char> skip = removed_;
    skip[size_t(i)] = skip[size_t(j)] = 1;
    while (int(chain.size()) < n) {
      const Edgelet& a = test_[size_t(chain[chain.size() - 2])];
      const Edgelet& b = test_[size_t(chain.back())];
      const double direction = std::atan2(b.y - a.y, b.x - a.x) + lib.path.angles[chain.size() - 1];
      const bool last_step = int(chain.size()) + 1 == n;
      int chosen = -1;
      uint64_t chosen_key = 0;
      for (int c : WedgeCandidates(test_, chain.back(), direction, s_.eps, s_.min_step_px, false, skip)) {
        const uint64_t next = ExtendKey(chain, key, c);
        if (last_step ? lib.table.count(next) > 0 : lib.prefixes.count(next) > 0) {
          chosen = c, chosen_key = next;
          break;
        }
        if (s_.step_choice == StepChoice::kNearest) break;
      }
      if (chosen < 0) {
        ++out_.stats.prefix_stops;
        return;
      }
      chain.push_back(chosen);
      skip[size_t(chosen)] = 1;
      key = chosen_key;
      ++out_.stats.extensions;
    }
    ++out_.stats.full_matches;
    Verify(lib, chain, key);
  }

  // True when H is a plausible view-to-image map: orientation kept, scale and anisotropy in range.
  bool Plausible(const Affine& H) const {
    if (!(H.Determinant() > 0)) return false;
    const auto [s1, s2] = H.SingularValues();
    const double scale = std::sqrt(s1 * s2);
    return scale >= s_.min_scale && scale <= s_.max_scale && s1 <= s_.max_anisotropy * s2;
  }

  void Verify(const PathLibrary& lib, const std::vector<int>& chain, uint64_t key) {
    const std::vector<LibraryEntry>& entries = lib.table.at(key);
    const size_t count = std::min(entries.size(), size_t(s_.max_entries_per_key));
    bool have = false;
    FrameMatch best;
    std::vector<int> best_match;
    for (size_t e = 0; e < count; ++e) {
      // An even stride over the bin when it holds more entries than are verified.
      const LibraryEntry& entry = entries[e * entries.size() / count];
      const ViewModel& view = views_[size_t(entry.view)];
      std::vector<std::array<double, 2>> src, dst;
      for (size_t q = 0; q < chain.size(); ++q) {
        const Edgelet& v = view.edgelets[size_t(lib.TupleOf(entry)[q])];
        src.push_back({v.x, v.y});
        dst.push_back({test_[size_t(chain[q])].x, test_[size_t(chain[q])].y});
      }
      const std::optional<Affine> H = LeastSquaresAffine(src, dst);
      if (!H || !Plausible(*H)) continue;
      ++out_.stats.verified;
      IceResult r = RefineIce(view.edgelets, grid_, *H, s_.ice, &removed_);
      if (!Plausible(r.H)) continue;
      if (!have || r.cost < best.cost) {
        have = true;
        best.view = entry.view, best.H = r.H, best.cost = r.cost;
        best_match = std::move(r.match);
      }
    }
    if (!have || !(best.cost < s_.alpha)) return;
    for (int m : best_match) {
      if (m >= 0) best.explained.push_back(m);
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
  KeyCodec codec_;
  EdgeletGrid grid_;
  std::vector<char> removed_;
  Clock::time_point start_;
  SearchOutcome out_;
};

}  // namespace

SearchOutcome SearchFrame(const std::vector<Edgelet>& test, const std::vector<PathLibrary>& libraries,
                          const std::vector<ViewModel>& views, const SearchSettings& settings, Rng& rng) {
  return Search(test, libraries, views, settings, rng).Run();
}

}  // namespace perceptbench::p04
