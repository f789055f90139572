// Deterministic random streams: every draw is seeded by (experiment seed, stable trial id).
#pragma once

#include <cstdint>
#include <random>
#include <string_view>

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

}  // namespace perceptbench
