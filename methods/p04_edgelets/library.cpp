#include "methods/p04_edgelets/library.h"

#include <algorithm>
#include <numeric>
#include <random>

namespace perceptbench::p04 {

FixedPath RandomPath(int n, Rng& rng) {
  std::uniform_real_distribution<double> theta0(0.0, M_PI), turn(-M_PI, M_PI);
  FixedPath path;
  path.angles.push_back(theta0(rng));
  for (int i = 0; i < n - 2; ++i) path.angles.push_back(turn(rng));
  return path;
}

std::vector<FoundConstellation> ViewConstellations(const PairTable& table, const FixedPath& path,
                                                   const LibrarySettings& settings, const KeyCodec& codec) {
  std::vector<FoundConstellation> all;
  const int64_t limit = int64_t(settings.max_per_view) * 8;
  EnumerateConstellations(table, path, settings.eps, codec, limit,
                          [&](const FoundConstellation& c) { all.push_back(c); });
  if (int64_t(all.size()) <= settings.max_per_view) return all;
  std::vector<FoundConstellation> kept;
  kept.reserve(size_t(settings.max_per_view));
  for (int k = 0; k < settings.max_per_view; ++k) {
    kept.push_back(std::move(all[size_t(int64_t(k) * int64_t(all.size()) / settings.max_per_view)]));
  }
  return kept;
}

namespace {

template <typename T>
void AppendBytes(const T& value, std::string* out) {
  out->append(reinterpret_cast<const char*>(&value), sizeof(T));
}

// Constellations each path finds in one view (capped as in ViewConstellations).
std::vector<int64_t> ViewRankCounts(const std::vector<Edgelet>& view, const std::vector<FixedPath>& paths,
                                    const LibrarySettings& settings, const KeyCodec& codec) {
  std::vector<int64_t> counts(paths.size(), 0);
  const int64_t limit = int64_t(settings.max_per_view);
  const PairTable table(view, settings.min_step_px);
  for (size_t p = 0; p < paths.size(); ++p) {
    counts[p] = EnumerateConstellations(table, paths[p], settings.eps, codec, limit, [](const FoundConstellation&) {});
  }
  return counts;
}

// Constellations each path finds in all views (capped per view as in ViewConstellations).
std::vector<int64_t> RankCounts(const std::vector<std::vector<Edgelet>>& views, const std::vector<FixedPath>& paths,
                                const LibrarySettings& settings, const KeyCodec& codec, RankCountCache* cache) {
  std::vector<int64_t> counts(paths.size(), 0);
  for (const std::vector<Edgelet>& view : views) {
    auto compute = [&] { return ViewRankCounts(view, paths, settings, codec); };
    const std::vector<int64_t> own = cache ? cache->Get(view, paths, settings, compute) : compute();
    for (size_t p = 0; p < paths.size(); ++p) counts[p] += own[p];
  }
  return counts;
}

}  // namespace

std::vector<int64_t> RankCountCache::Get(const std::vector<Edgelet>& view, const std::vector<FixedPath>& paths,
                                         const LibrarySettings& settings,
                                         const std::function<std::vector<int64_t>()>& compute) {
  std::string inputs;
  for (double v : {double(settings.n), settings.eps, double(settings.paths_drawn), double(settings.paths_kept),
                   settings.phi_bin_rad, settings.log_delta_bin, settings.min_step_px, double(settings.max_per_view)}) {
    AppendBytes(v, &inputs);
  }
  for (const FixedPath& path : paths) {
    AppendBytes(path.angles.size(), &inputs);
    for (double a : path.angles) AppendBytes(a, &inputs);
  }
  std::string edgelets;
  for (const Edgelet& e : view) AppendBytes(e.x, &edgelets), AppendBytes(e.y, &edgelets), AppendBytes(e.ori, &edgelets);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto by_inputs = counts_.find(inputs);
    if (by_inputs != counts_.end()) {
      const auto found = by_inputs->second.find(edgelets);
      if (found != by_inputs->second.end()) {
        ++reused_;
        return found->second;
      }
    }
  }
  std::vector<int64_t> counts = compute();
  std::lock_guard<std::mutex> lock(mutex_);
  ++computed_;
  counts_[inputs].emplace(std::move(edgelets), counts);
  return counts;
}

int64_t RankCountCache::Computed() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return computed_;
}

int64_t RankCountCache::Reused() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return reused_;
}

Result<std::vector<PathLibrary>> TrainLibraries(const std::vector<std::vector<Edgelet>>& views,
                                                const LibrarySettings& settings, Rng& rng, RankCountCache* cache) {
  const KeyCodec codec(settings.phi_bin_rad, settings.log_delta_bin);
  std::vector<FixedPath> drawn;
  for (int i = 0; i < settings.paths_drawn; ++i) drawn.push_back(RandomPath(settings.n, rng));
  const std::vector<int64_t> counts = RankCounts(views, drawn, settings, codec, cache);
  std::vector<size_t> order(drawn.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return counts[a] > counts[b]; });
  std::vector<PathLibrary> libraries;
  for (size_t rank = 0; rank < order.size() && int(libraries.size()) < settings.paths_kept; ++rank) {
    if (counts[order[rank]] == 0) break;
    PathLibrary lib;
    lib.path = drawn[order[rank]];
    lib.ranked_count = counts[order[rank]];
    libraries.push_back(std::move(lib));
  }
  if (libraries.empty()) {
    return InvalidInput("no constellation on any of the " + std::to_string(settings.paths_drawn) +
                        " drawn paths in " + std::to_string(views.size()) + " views (n = " +
                        std::to_string(settings.n) + ", eps = " + std::to_string(settings.eps) + ")");
  }
  for (size_t v = 0; v < views.size(); ++v) {
    const PairTable table(views[v], settings.min_step_px);
    for (PathLibrary& lib : libraries) {
      for (const FoundConstellation& c : ViewConstellations(table, lib.path, settings, codec)) {
        lib.table[c.key].push_back({int32_t(v), int32_t(lib.tuples.size())});
        lib.tuples.insert(lib.tuples.end(), c.tuple.begin(), c.tuple.end());
        lib.prefixes.insert(c.prefixes.begin(), c.prefixes.end());
      }
    }
  }
  return libraries;
}

}  // namespace perceptbench::p04
