// Deterministic random streams: every draw is seeded by (experiment seed, stable trial id).
#pragma once

#include <algorithm>
#include <cstdint>
#include <random>
#include <string_view>
#include <utility>
#include <vector>

namespace perceptbench {

/// 64-bit FNV-1a of a string (stable across platforms and runs).
inline uint64_t Fnv1a64(std::string_view s) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

/// splitmix64 finaliser: spreads nearby seeds to unrelated streams.
inline uint64_t SplitMix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

/// Seed for one stream: experiment seed + trial id + purpose (e.g. "kinect_noise").
inline uint64_t StreamSeed(uint64_t experiment_seed, std::string_view trial_id, std::string_view purpose = {}) {
  return SplitMix64(experiment_seed ^ SplitMix64(Fnv1a64(trial_id)) ^ (SplitMix64(Fnv1a64(purpose)) << 1));
}

/// The engine every component uses (std::mt19937_64 is specified bit-exactly by the standard).
/// Note: std distributions are not bit-exact across standard libraries; we pin libstdc++ (Debian 12).
using Rng = std::mt19937_64;

/// `k` elements of `items` drawn uniformly without replacement (a partial Fisher-Yates shuffle of the
/// indices, from `rng`), kept in their order in `items`. Requires k <= items.size().
template <class T>
std::vector<T> RandomSubset(const std::vector<T>& items, size_t k, Rng& rng) {
  std::vector<size_t> order(items.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  for (size_t i = 0; i < k; ++i) {
    std::uniform_int_distribution<size_t> pick(i, order.size() - 1);
    std::swap(order[i], order[pick(rng)]);
  }
  order.resize(k);
  std::sort(order.begin(), order.end());
  std::vector<T> kept;
  for (size_t i : order) kept.push_back(items[i]);
  return kept;
}

}  // namespace perceptbench
