#include "methods/p04_edgelets/constellation.h"

#include <algorithm>
#include <cmath>

#include "datasets/core/check.h"

namespace perceptbench::p04 {

double WrapPi(double a) {
  a = std::remainder(a, 2 * M_PI);  // [-pi, pi]
  return a <= -M_PI ? a + 2 * M_PI : a;
}

double WrapHalfPi(double a) {
  a = std::remainder(a, M_PI);  // [-pi/2, pi/2]
  return a >= M_PI / 2 ? a - M_PI : a;
}

Descriptor Describe(const std::vector<Edgelet>& tuple) {
  PB_CHECK(tuple.size() >= 3);
  Descriptor d;
  std::vector<double> dir, len;
  for (size_t i = 0; i + 1 < tuple.size(); ++i) {
    const double dx = tuple[i + 1].x - tuple[i].x, dy = tuple[i + 1].y - tuple[i].y;
    dir.push_back(std::atan2(dy, dx));
    len.push_back(std::hypot(dx, dy));
    PB_CHECK(len.back() > 0);
    d.phi.push_back(WrapHalfPi(tuple[i + 1].ori - tuple[i].ori));
  }
  double theta0 = std::remainder(dir[0] - tuple[0].ori, M_PI);
  if (theta0 < 0) theta0 += M_PI;
  d.theta.push_back(theta0);
  for (size_t i = 0; i + 1 < dir.size(); ++i) {
    d.theta.push_back(WrapPi(dir[i + 1] - dir[i]));
    d.delta.push_back(len[i + 1] / len[i]);
  }
  return d;
}

KeyCodec::KeyCodec(double phi_bin_rad, double log_delta_bin) : phi_bin_rad_(phi_bin_rad), log_delta_bin_(log_delta_bin) {
  PB_CHECK(phi_bin_rad >= M_PI / 64 - 1e-12 && log_delta_bin > 0);
}

namespace {

// The bin of `value` among bins of `width` centred on multiples of it, and the neighbour when value lies
// within margin (a fraction of a bin) of the bin's lower or upper edge.
void SoftBin(double value, double width, double margin, int* bin, int* neighbour) {
  const double u = value / width + 0.5;
  *bin = int(std::floor(u));
  const double frac = u - *bin;
  *neighbour = frac < margin ? *bin - 1 : frac > 1 - margin ? *bin + 1 : *bin;
}

}  // namespace

KeyCodec::Bins KeyCodec::PhiBins(double phi, double margin) const {
  // Bins are centred on 0 (parallel edgelets, equal steps: frequent in man-made outlines, which a bin
  // edge at 0 would split by noise); the phi bins wrap around at +-pi/2.
  const int phi_bins = std::clamp(int(std::lround(M_PI / phi_bin_rad_)), 1, 64);
  int bin = 0, neighbour = 0;
  SoftBin(WrapHalfPi(phi), phi_bin_rad_, margin, &bin, &neighbour);
  auto wrap = [&](int b) { return ((b % phi_bins) + phi_bins) % phi_bins; };
  Bins out{{wrap(bin), wrap(neighbour)}, 1};
  if (out.bin[1] != out.bin[0]) out.count = 2;
  return out;
}

KeyCodec::Bins KeyCodec::DeltaBins(double delta, double margin) const {
  int bin = 0, neighbour = 0;
  SoftBin(std::log(delta), log_delta_bin_, margin, &bin, &neighbour);
  auto clamp = [](int b) { return std::clamp(b, -64, 63) + 64; };
  Bins out{{clamp(bin), clamp(neighbour)}, 1};
  if (out.bin[1] != out.bin[0]) out.count = 2;
  return out;
}

uint64_t KeyCodec::Compose(uint64_t prefix, int k, int phi_bin, int delta_bin) const {
  PB_CHECK(k >= 1 && k < kMaxEdgelets);
  // Bit offset of the values of edgelet k + 1: 3 + 6 (edgelet 2) + 13 per later edgelet.
  const int shift = k == 1 ? 3 : 3 + 6 + 13 * (k - 2);
  uint64_t bits = (prefix & ~uint64_t(7)) | (uint64_t(phi_bin) << shift);
  if (k >= 2) bits |= uint64_t(delta_bin) << (shift + 6);
  return bits | uint64_t(k - 1);
}

uint64_t KeyCodec::Extend(uint64_t prefix, int k, double phi, double delta) const {
  return Compose(prefix, k, PhiBins(phi, 0).bin[0], k >= 2 ? DeltaBins(delta, 0).bin[0] : 0);
}

void KeyCodec::ExtendSoft(uint64_t prefix, int k, double phi, double delta, double margin,
                          std::vector<uint64_t>* out) const {
  PB_CHECK(margin >= 0 && margin <= 0.5);
  const Bins phis = PhiBins(phi, margin);
  const Bins deltas = k >= 2 ? DeltaBins(delta, margin) : Bins{{0, 0}, 1};
  for (int p = 0; p < phis.count; ++p) {
    for (int d = 0; d < deltas.count; ++d) out->push_back(Compose(prefix, k, phis.bin[p], deltas.bin[d]));
  }
}

uint64_t KeyCodec::KeyOf(const std::vector<Edgelet>& tuple) const {
  PB_CHECK(tuple.size() >= 2 && int(tuple.size()) <= kMaxEdgelets);
  uint64_t key = 0;
  double previous_length = 0;
  for (size_t k = 1; k < tuple.size(); ++k) {
    const double length = std::hypot(tuple[k].x - tuple[k - 1].x, tuple[k].y - tuple[k - 1].y);
    key = Extend(key, int(k), tuple[k].ori - tuple[k - 1].ori, k >= 2 ? length / previous_length : 1.0);
    previous_length = length;
  }
  return key;
}

PairTable::PairTable(const std::vector<Edgelet>& edgelets, double min_step_px)
    : edgelets_(edgelets), sorted_(edgelets.size()) {
  const double min_sq = min_step_px * min_step_px;
  for (size_t i = 0; i < edgelets_.size(); ++i) {
    std::vector<Partner>& row = sorted_[i];
    for (size_t j = 0; j < edgelets_.size(); ++j) {
      const double dx = edgelets_[j].x - edgelets_[i].x, dy = edgelets_[j].y - edgelets_[i].y;
      if (j == i || dx * dx + dy * dy < min_sq || dx * dx + dy * dy == 0) continue;
      row.push_back({float(std::atan2(dy, dx)), int(j)});
    }
    std::sort(row.begin(), row.end(),
              [](const Partner& a, const Partner& b) { return a.direction < b.direction || (a.direction == b.direction && a.j < b.j); });
  }
}

double PairTable::Direction(int i, int j) const {
  return std::atan2(edgelets_[size_t(j)].y - edgelets_[size_t(i)].y, edgelets_[size_t(j)].x - edgelets_[size_t(i)].x);
}

double PairTable::Length(int i, int j) const {
  return std::hypot(edgelets_[size_t(j)].x - edgelets_[size_t(i)].x, edgelets_[size_t(j)].y - edgelets_[size_t(i)].y);
}

void PairTable::ForEachInWedge(int i, double direction, double eps, const std::function<void(int)>& f) const {
  const std::vector<Partner>& row = sorted_[size_t(i)];
  const double c = WrapPi(direction);
  auto visit = [&](double lo, double hi) {
    auto it = std::lower_bound(row.begin(), row.end(), lo, [](const Partner& p, double v) { return p.direction < v; });
    for (; it != row.end() && it->direction <= hi; ++it) {
      if (std::abs(WrapPi(it->direction - c)) < eps) f(it->j);
    }
  };
  // The float directions are compared exactly by the WrapPi test; the ranges add a float margin.
  const double margin = 1e-6;
  visit(c - eps - margin, c + eps + margin);
  if (c - eps - margin < -M_PI) visit(c - eps - margin + 2 * M_PI, M_PI + margin);
  if (c + eps + margin > M_PI) visit(-M_PI - margin, c + eps + margin - 2 * M_PI);
}

namespace {

struct Enumerator {
  const PairTable& table;
  const FixedPath& path;
  double eps;
  const KeyCodec& codec;
  int64_t limit;
  const std::function<void(const FoundConstellation&)>& emit;
  int64_t count = 0;
  FoundConstellation chain;
  std::vector<double> lengths;  // |v_k| along the chain

  bool InChain(int j) const { return std::find(chain.tuple.begin(), chain.tuple.end(), j) != chain.tuple.end(); }

  // Adds edgelet j as edgelet k + 1 of the chain (k edgelets so far) and recurses.
  void Push(int j, int k, uint64_t prefix) {
    const int last = chain.tuple.back();
    const double length = table.Length(last, j);
    const double phi = table.edgelet(j).ori - table.edgelet(last).ori;
    const uint64_t key = codec.Extend(prefix, k, phi, k >= 2 ? length / lengths.back() : 1.0);
    chain.tuple.push_back(j);
    lengths.push_back(length);
    if (int(chain.tuple.size()) == path.size()) {
      chain.key = key;
      emit(chain);
      ++count;
    } else {
      chain.prefixes.push_back(key);
      Grow(key);
      chain.prefixes.pop_back();
    }
    chain.tuple.pop_back();
    lengths.pop_back();
  }

  void Grow(uint64_t prefix) {
    const int k = int(chain.tuple.size());
    const int a = chain.tuple[size_t(k) - 2], b = chain.tuple[size_t(k) - 1];
    const double direction = table.Direction(a, b) + path.angles[size_t(k) - 1];
    table.ForEachInWedge(b, direction, eps, [&](int j) {
      if (count < limit && !InChain(j)) Push(j, k, prefix);
    });
  }

  void Run() {
    for (int i = 0; i < table.size() && count < limit; ++i) {
      chain.tuple = {i};
      for (double half_turn : {0.0, M_PI}) {
        table.ForEachInWedge(i, table.edgelet(i).ori + path.angles[0] + half_turn, eps, [&](int j) {
          if (count < limit) Push(j, 1, 0);
        });
      }
    }
  }
};

}  // namespace

int64_t EnumerateConstellations(const PairTable& table, const FixedPath& path, double eps, const KeyCodec& codec,
                                int64_t limit, const std::function<void(const FoundConstellation&)>& emit) {
  PB_CHECK(path.size() >= 3 && path.size() <= KeyCodec::kMaxEdgelets);
  Enumerator e{table, path, eps, codec, limit, emit, 0, {}, {}};
  e.Run();
  return e.count;
}

}  // namespace perceptbench::p04
