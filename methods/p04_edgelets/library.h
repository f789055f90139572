// p04 training (Sec. III-C): random fixed paths ranked by the constellations they find in all views,
// the best kept, and per kept path an indexed library: quantised (Phi, Delta) key -> (view, n-tuple
// of the view's edgelets), plus the set of quantised prefixes for the early stop of the search.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "datasets/core/rng.h"
#include "datasets/core/status.h"
#include "methods/p04_edgelets/constellation.h"

namespace perceptbench::p04 {

/// What training needs from the detector's params (p04_edgelets.h documents each value).
struct LibrarySettings {
  int n = 5;
  double eps = 0.02;
  int paths_drawn = 100;
  int paths_kept = 6;
  double phi_bin_rad = M_PI / 18;
  double log_delta_bin = 0.15;
  double min_step_px = 10;
  int max_per_view = 2000;
};

/// One library entry: the view and the first index of its n-tuple in PathLibrary::tuples.
struct LibraryEntry {
  int32_t view = 0;
  int32_t tuple = 0;
};

/// The library of one fixed path.
struct PathLibrary {
  FixedPath path;
  /// Constellations the path found in all views when it was ranked (each view capped at max_per_view).
  int64_t ranked_count = 0;
  std::unordered_map<uint64_t, std::vector<LibraryEntry>> table;
  std::unordered_set<uint64_t> prefixes;
  std::vector<int32_t> tuples;  // n indices per entry, into the view's edgelets

  /// The view edgelet indices of `entry`'s tuple.
  const int32_t* TupleOf(const LibraryEntry& entry) const { return tuples.data() + entry.tuple; }
  size_t EntryCount() const { return tuples.size(); }
};

/// A random path of `n` edgelets: theta0 uniform in [0, pi), turns uniform in [-pi, pi) (the paper
/// draws 100 paths and does not give their distribution; uniform angles are the unbiased choice).
FixedPath RandomPath(int n, Rng& rng);

/// The constellations of one view along `path`, at most max_per_view: when there are more, an even
/// stride over the enumeration order (start edgelet, then direction), so the kept ones spread over
/// the whole view instead of the first edgelets only. The enumeration itself stops after
/// 8 x max_per_view (a dense view's blow-up is cut there; the stride then covers those).
std::vector<FoundConstellation> ViewConstellations(const PairTable& table, const FixedPath& path,
                                                   const LibrarySettings& settings, const KeyCodec& codec);

/// The ranking's counts per view (the constellations each drawn path finds in it), shared by trainings
/// whose libraries hold the same views (p04 Fig. 10: 17 libraries over 10 objects). An entry is keyed by
/// the settings, the drawn paths and the view's edgelets (their exact bytes), so it is only reused for the
/// same input and a training ranks exactly as without the cache. Thread-safe: two trainings may compute
/// one view at once (the same counts); entries live as long as the cache.
class RankCountCache {
 public:
  /// The counts of `view` for `paths`: the stored ones, else `compute()`'s, stored.
  std::vector<int64_t> Get(const std::vector<Edgelet>& view, const std::vector<FixedPath>& paths,
                           const LibrarySettings& settings, const std::function<std::vector<int64_t>()>& compute);
  /// Views whose counts were computed / found stored (for tests).
  int64_t Computed() const;
  int64_t Reused() const;

 private:
  mutable std::mutex mutex_;
  // settings and paths -> view edgelets -> counts
  std::map<std::string, std::map<std::string, std::vector<int64_t>>> counts_;
  int64_t computed_ = 0, reused_ = 0;
};

/// Draws settings.paths_drawn paths from `rng`, ranks them by the constellations found in all views
/// (ties: the earlier draw), keeps the best settings.paths_kept that found any, and fills their
/// libraries. InvalidInput when no drawn path finds a constellation in any view. With `cache`, a view's
/// counts come from it when it holds them (the same libraries as without).
Result<std::vector<PathLibrary>> TrainLibraries(const std::vector<std::vector<Edgelet>>& views,
                                                const LibrarySettings& settings, Rng& rng,
                                                RankCountCache* cache = nullptr);

}  // namespace perceptbench::p04
