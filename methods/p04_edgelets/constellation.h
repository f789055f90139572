// p04 constellations (Sec. III-A, III-C): ordered n-tuples of edgelets, their descriptor
// f(c) = (Theta, Phi, Delta), the quantised fixed-path key f_Theta(c) = (Phi, Delta) of 2n - 3 values,
// and the exhaustive enumeration of the constellations of one view along a fixed path.
//
// Angles (radians): theta0 is the direction of v1 relative to e1's orientation, modulo pi (edgelets
// are undirected); theta1..theta(n-2) are SIGNED turns from v_i to v_i+1 in (-pi, pi]. The paper
// writes cos(theta_i), which cannot tell a left turn from a right one, so a path and its mirror image
// would share one library; the signed turn keeps them apart (a mirrored view is not a view of a rigid
// object). phi_i is the signed orientation change from e_i to e_i+1, wrapped to [-pi/2, pi/2).
// delta_i = |v_i+1| / |v_i|.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "methods/p04_edgelets/edgelets.h"

namespace perceptbench::p04 {

/// a wrapped to (-pi, pi].
double WrapPi(double a);
/// a wrapped to [-pi/2, pi/2) (the difference of two undirected orientations).
double WrapHalfPi(double a);

/// A fixed path Theta_k: angles[0] = theta0 in [0, pi), angles[1..] = signed turns in (-pi, pi].
/// A constellation along it has angles.size() + 1 edgelets.
struct FixedPath {
  std::vector<double> angles;
  int size() const { return int(angles.size()) + 1; }
};

/// The full descriptor of an ordered tuple (Sec. III-A).
struct Descriptor {
  std::vector<double> theta;  // n - 1: theta0 (mod pi), then n - 2 signed turns
  std::vector<double> phi;    // n - 1
  std::vector<double> delta;  // n - 2
};
/// REQUIRES: tuple.size() >= 3 and consecutive centres distinct.
Descriptor Describe(const std::vector<Edgelet>& tuple);

/// Quantisation of (Phi, Delta) into one 64-bit key; also the keys of prefixes (the first k edgelets,
/// k >= 2), so the search can stop as soon as no library constellation starts like the test chain.
/// Layout: bits 0-2 hold k - 2; then per added edgelet its phi bin (6 bits; round(pi / phi_bin_rad)
/// bins of phi_bin_rad centred on multiples of it, wrapping at +-pi/2) and, from the third edgelet on,
/// its log-delta bin (7 bits; round(log(delta) / log_delta_bin) clamped to [-64, 63], so ratios beyond
/// exp(+-64 bins) share the end bins).
/// Exact (collision-free) for n <= 6.
class KeyCodec {
 public:
  static constexpr int kMaxEdgelets = 6;
  /// REQUIRES: phi_bin_rad >= pi / 64, log_delta_bin > 0 (checked).
  KeyCodec(double phi_bin_rad, double log_delta_bin);
  /// The key of the one-step extension of `prefix` (the key of the first k edgelets, 0 for k = 1) by
  /// edgelet k + 1: phi = its orientation change, delta = the new vector's length over the previous
  /// one's (ignored when k = 1). `k` is the prefix's edgelet count.
  uint64_t Extend(uint64_t prefix, int k, double phi, double delta) const;
  /// Extend with soft bins (multi-probe): the extension's key in the values' own bins and, for a value
  /// within `margin` bins (0 <= margin <= 0.5, a fraction of one bin) of its bin's edge, also the key
  /// with that value in the neighbouring bin; 1-4 distinct keys appended to *out. margin 0 is Extend.
  void ExtendSoft(uint64_t prefix, int k, double phi, double delta, double margin, std::vector<uint64_t>* out) const;
  /// The key of a whole tuple (REQUIRES: 2 <= size <= kMaxEdgelets, distinct consecutive centres).
  uint64_t KeyOf(const std::vector<Edgelet>& tuple) const;

 private:
  // The value's bin (centred on multiples of the bin width) and, within margin of an edge, its neighbour.
  struct Bins {
    int bin[2];
    int count;
  };
  Bins PhiBins(double phi, double margin) const;
  Bins DeltaBins(double delta, double margin) const;
  uint64_t Compose(uint64_t prefix, int k, int phi_bin, int delta_bin) const;
  double phi_bin_rad_, log_delta_bin_;
};

/// Directions and lengths of every ordered pair of one view's edgelets, with each edgelet's partners
/// sorted by direction so a wedge query is a binary search (training visits every view once per drawn
/// path).
class PairTable {
 public:
  /// Pairs closer than min_step_px are left out.
  PairTable(const std::vector<Edgelet>& edgelets, double min_step_px);
  int size() const { return int(edgelets_.size()); }
  const Edgelet& edgelet(int i) const { return edgelets_[size_t(i)]; }
  /// Calls f(j) for every j whose direction from i lies within eps of `direction` (radians).
  void ForEachInWedge(int i, double direction, double eps, const std::function<void(int)>& f) const;
  double Direction(int i, int j) const;
  double Length(int i, int j) const;

 private:
  struct Partner {
    float direction;  // atan2, [-pi, pi]
    int j;
  };
  std::vector<Edgelet> edgelets_;
  std::vector<std::vector<Partner>> sorted_;  // per i, by direction
};

/// One constellation found in a view: its key, and the prefix keys of its first 2..n-1 edgelets.
struct FoundConstellation {
  uint64_t key = 0;
  std::vector<uint64_t> prefixes;  // n - 2 keys
  std::vector<int> tuple;          // n edgelet indices
};

/// Every constellation of `table` along `path` within eps (every start edgelet, every branch; each
/// edgelet at most once per tuple), in a fixed order (start index, then partner direction), stopping
/// after `limit` of them. `emit` is called for each. Returns how many were emitted.
int64_t EnumerateConstellations(const PairTable& table, const FixedPath& path, double eps, const KeyCodec& codec,
                                int64_t limit, const std::function<void(const FoundConstellation&)>& emit);

}  // namespace perceptbench::p04
