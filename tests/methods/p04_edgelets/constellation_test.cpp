// p04 constellation geometry, enumeration along a fixed path, ICE and Eqs. 2-3 (methods/p04_edgelets/).
#include "methods/p04_edgelets/constellation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "methods/p04_edgelets/ice.h"
#include "methods/p04_edgelets/search.h"
#include "tests/support/test_support.h"

namespace perceptbench::p04 {
namespace {

using test_support::kPi;

// Five edgelets at irregular places and orientations (no value near a quantisation boundary matters:
// the checks compare keys of exactly transformed copies).
std::vector<Edgelet> FiveEdgelets() {
  return {{100, 100, 0.3}, {160, 90, 1.2}, {190, 150, 2.5}, {120, 200, 0.9}, {60, 170, 3.0}};
}

// e mapped by rotation `angle`, scale s, translation (tx, ty), optionally mirrored in x first.
Edgelet SimilarityOf(const Edgelet& e, double angle, double s, double tx, double ty, bool mirror) {
  const double x = mirror ? -e.x : e.x;
  double ori = (mirror ? kPi - e.ori : e.ori) + angle;
  ori = std::fmod(ori, kPi);
  if (ori < 0) ori += kPi;
  return {s * (std::cos(angle) * x - std::sin(angle) * e.y) + tx, s * (std::sin(angle) * x + std::cos(angle) * e.y) + ty,
          ori};
}

TEST(P04Constellation, KeyInvariantToSimilarityNotToMirror) {
  const std::vector<Edgelet> tuple = FiveEdgelets();
  const KeyCodec codec(kPi / 18, 0.15);
  const Descriptor d = Describe(tuple);
  ASSERT_EQ(d.theta.size(), 4u);
  ASSERT_EQ(d.phi.size(), 4u);
  ASSERT_EQ(d.delta.size(), 3u);
  std::vector<Edgelet> moved, mirrored;
  for (const Edgelet& e : tuple) {
    moved.push_back(SimilarityOf(e, 0.7, 1.6, 300, -40, false));
    mirrored.push_back(SimilarityOf(e, 0.7, 1.6, 300, -40, true));
  }
  const Descriptor dm = Describe(moved);
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(dm.theta[i], d.theta[i], 1e-9) << i;
    EXPECT_NEAR(dm.phi[i], d.phi[i], 1e-9) << i;
  }
  for (size_t i = 0; i < 3; ++i) EXPECT_NEAR(dm.delta[i], d.delta[i], 1e-9) << i;
  EXPECT_EQ(codec.KeyOf(moved), codec.KeyOf(tuple));
  // The mirror image turns the other way and flips every relative orientation.
  const Descriptor dr = Describe(mirrored);
  for (size_t i = 1; i < 4; ++i) EXPECT_NEAR(dr.theta[i], -d.theta[i], 1e-9) << i;
  for (size_t i = 0; i < 4; ++i) EXPECT_NEAR(std::remainder(dr.phi[i] + d.phi[i], kPi), 0.0, 1e-9) << i;
  for (size_t i = 0; i < 3; ++i) EXPECT_NEAR(dr.delta[i], d.delta[i], 1e-9) << i;
  EXPECT_NE(codec.KeyOf(mirrored), codec.KeyOf(tuple));
  // A prefix key is the key of the shorter tuple.
  EXPECT_EQ(codec.KeyOf({tuple[0], tuple[1], tuple[2]}), codec.KeyOf({moved[0], moved[1], moved[2]}));
  EXPECT_NE(codec.KeyOf({tuple[0], tuple[1], tuple[2]}), codec.KeyOf(tuple));
}

TEST(P04Constellation, SoftBinsProbeTheNeighbourNearAnEdge) {
  const KeyCodec codec(kPi / 18, 0.15);
  const double w = kPi / 18;
  std::vector<uint64_t> keys;
  // Mid-bin values: one key, the hard one, whatever the margin.
  codec.ExtendSoft(0, 1, 2 * w, 1.0, 0.25, &keys);
  ASSERT_EQ(keys.size(), 1u);
  EXPECT_EQ(keys[0], codec.Extend(0, 1, 2 * w, 1.0));
  // phi 0.45 bins above a bin centre: within 0.25 of the edge at 0.5, so the next bin too; margin 0 is Extend.
  keys.clear();
  codec.ExtendSoft(0, 1, 2.45 * w, 1.0, 0.25, &keys);
  ASSERT_EQ(keys.size(), 2u);
  EXPECT_EQ(keys[0], codec.Extend(0, 1, 2.45 * w, 1.0));
  EXPECT_EQ(keys[1], codec.Extend(0, 1, 2.55 * w, 1.0));
  keys.clear();
  codec.ExtendSoft(0, 1, 2.45 * w, 1.0, 0.0, &keys);
  EXPECT_EQ(keys, std::vector<uint64_t>{codec.Extend(0, 1, 2.45 * w, 1.0)});
  // Both values near an edge: phi 0.05 bins above the edge between the bin at -pi/2 + w and the bin at
  // -pi/2 (the same as +pi/2: the bins wrap), log delta 0.05 bins under the edge at -0.5 bins; four keys.
  const uint64_t prefix = codec.Extend(0, 1, 0.3, 1.0);
  const double phi = -kPi / 2 + 0.55 * w, delta = std::exp(-0.55 * 0.15);
  keys.clear();
  codec.ExtendSoft(prefix, 2, phi, delta, 0.1, &keys);
  ASSERT_EQ(keys.size(), 4u);
  std::sort(keys.begin(), keys.end());
  for (double p : {phi, kPi / 2 - 0.2 * w}) {
    for (double d : {delta, std::exp(-0.45 * 0.15)}) {
      EXPECT_TRUE(std::binary_search(keys.begin(), keys.end(), codec.Extend(prefix, 2, p, d))) << p << " " << d;
    }
  }
}

TEST(P04Constellation, EnumerationFindsPlantedConstellation) {
  const FixedPath path{{0.8, 1.1, -0.6, 2.0}};
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0, 400), o(0, kPi);
  std::vector<Edgelet> edgelets;
  for (int i = 0; i < 150; ++i) edgelets.push_back({u(rng), u(rng), o(rng)});
  // The planted chain: e1 at (200, 200), then steps of 40, 55, 35, 60 px along the path's turns.
  const std::vector<double> lengths = {40, 55, 35, 60};
  Edgelet e{200, 200, 0.4};
  double direction = e.ori + path.angles[0];
  std::vector<int> planted = {int(edgelets.size())};
  edgelets.push_back(e);
  for (size_t k = 0; k < lengths.size(); ++k) {
    if (k > 0) direction += path.angles[k];
    e = {e.x + lengths[k] * std::cos(direction), e.y + lengths[k] * std::sin(direction), o(rng)};
    planted.push_back(int(edgelets.size()));
    edgelets.push_back(e);
  }
  const PairTable table(edgelets, 10);
  const KeyCodec codec(kPi / 18, 0.15);
  std::vector<std::vector<int>> found;
  uint64_t planted_key = 0;
  const int64_t count = EnumerateConstellations(table, path, 0.02, codec, 1000000, [&](const FoundConstellation& c) {
    found.push_back(c.tuple);
    if (c.tuple == planted) planted_key = c.key;
    EXPECT_EQ(c.prefixes.size(), 3u);
  });
  EXPECT_EQ(count, int64_t(found.size()));
  EXPECT_NE(std::find(found.begin(), found.end(), planted), found.end());
  std::vector<Edgelet> tuple;
  for (int i : planted) tuple.push_back(edgelets[size_t(i)]);
  EXPECT_EQ(planted_key, codec.KeyOf(tuple));
  // Every tuple found follows the path within eps.
  for (const std::vector<int>& t : found) {
    std::vector<Edgelet> c;
    for (int i : t) c.push_back(edgelets[size_t(i)]);
    const Descriptor d = Describe(c);
    EXPECT_LT(std::abs(std::remainder(d.theta[0] - path.angles[0], kPi)), 0.02);
    for (size_t k = 1; k < 4; ++k) EXPECT_LT(std::abs(WrapPi(d.theta[k] - path.angles[k])), 0.02);
  }
  // A tighter cap stops the enumeration there.
  EXPECT_EQ(EnumerateConstellations(table, path, 0.02, codec, 1, [](const FoundConstellation&) {}), 1);
}

TEST(P04Ice, IceRecoversKnownAffine) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 200), o(0, kPi);
  std::vector<Edgelet> view;
  for (int i = 0; i < 60; ++i) view.push_back({u(rng), u(rng), o(rng)});
  Affine truth;
  const double angle = 0.35, s = 1.15;
  truth.a = s * std::cos(angle), truth.b = -s * std::sin(angle) + 0.05, truth.tx = 120;
  truth.c = s * std::sin(angle), truth.d = s * std::cos(angle), truth.ty = 40;
  std::vector<Edgelet> test;
  for (const Edgelet& e : view) test.push_back(truth.Map(e));
  const EdgeletGrid grid(test, 8);
  Affine start = truth;
  start.tx += 2.0, start.ty -= 1.5, start.b += 0.01;
  const IceSettings settings;  // lambda 10, beta 8, 10 steps
  const IceResult r = RefineIce(view, grid, start, settings, nullptr);
  EXPECT_NEAR(r.H.a, truth.a, 1e-9);
  EXPECT_NEAR(r.H.b, truth.b, 1e-9);
  EXPECT_NEAR(r.H.c, truth.c, 1e-9);
  EXPECT_NEAR(r.H.d, truth.d, 1e-9);
  EXPECT_NEAR(r.H.tx, truth.tx, 1e-6);
  EXPECT_NEAR(r.H.ty, truth.ty, 1e-6);
  EXPECT_NEAR(r.cost, 0.0, 1e-6);
  for (size_t i = 0; i < view.size(); ++i) EXPECT_EQ(r.match[i], int(i));
  EXPECT_GE(r.steps, 1);
  // Removed test edgelets cannot be matched: with half of them removed, half the view costs beta.
  std::vector<char> removed(test.size(), 0);
  for (size_t j = 0; j < test.size(); j += 2) removed[j] = 1;
  const IceResult half = RefineIce(view, grid, truth, settings, &removed);
  EXPECT_NEAR(half.cost, settings.beta / 2, 0.5);
}

TEST(P04Ice, Eqs2And3MatchHandComputedCases) {
  // Eq. 2: position distance 5 px + lambda x 0.2 rad.
  EXPECT_NEAR(EdgeletDistance({0, 0, 0.1}, {3, 4, 0.3}, 10), 7.0, 1e-12);
  // Undirected orientations: 0.05 and pi - 0.05 are 0.1 rad apart.
  EXPECT_NEAR(EdgeletDistance({1, 1, 0.05}, {1, 1, kPi - 0.05}, 10), 1.0, 1e-12);
  // Eq. 1: the closest within beta, else none.
  const EdgeletGrid grid({{10, 10, 0}, {14, 10, 0}, {40, 40, 1.0}}, 8);
  double d = 0;
  EXPECT_EQ(grid.Closest({13, 10, 0}, 10, 8, nullptr, &d), 1);
  EXPECT_NEAR(d, 1.0, 1e-12);
  EXPECT_EQ(grid.Closest({25, 25, 0}, 10, 8, nullptr, &d), -1);
  EXPECT_EQ(d, 8.0);
  // Eq. 3: view edgelets matched to test 0, 0, 1 and one unmatched; distances 1, 3, 10 (capped at
  // beta = 8) and beta: (1 + 3 + 8 + 8) / 4 = 5; distinct / matched = 2 / 3.
  IceSettings s;
  s.beta = 8;
  EXPECT_NEAR(DetectionCost({0, 0, 1, -1}, {1, 3, 10, 8}, s), 5.0 * 2 / 3, 1e-12);
  s.ratio = CostRatio::kMatchedOverDistinct;
  EXPECT_NEAR(DetectionCost({0, 0, 1, -1}, {1, 3, 10, 8}, s), 5.0 * 3 / 2, 1e-12);
  // Nothing matched: every edgelet costs beta, ratio 1.
  EXPECT_NEAR(DetectionCost({-1, -1}, {8, 8}, s), 8.0, 1e-12);
  // Least squares through exact correspondences; collinear points give none.
  EXPECT_FALSE(LeastSquaresAffine({{0, 0}, {1, 1}, {2, 2}, {3, 3}}, {{0, 0}, {1, 1}, {2, 2}, {3, 3}}).has_value());
  const std::optional<Affine> h = LeastSquaresAffine({{0, 0}, {10, 0}, {0, 10}, {10, 10}}, {{5, 5}, {5, 25}, {-15, 5}, {-15, 25}});
  ASSERT_TRUE(h.has_value());
  EXPECT_NEAR(h->a, 0, 1e-12);
  EXPECT_NEAR(h->b, -2, 1e-12);
  EXPECT_NEAR(h->c, 2, 1e-12);
  EXPECT_NEAR(h->d, 0, 1e-12);
  EXPECT_NEAR(h->tx, 5, 1e-12);
  EXPECT_NEAR(h->ty, 5, 1e-12);
}

TEST(P04Edgelets, CutsSegmentsIntoEqualPieces) {
  // 25 px -> 3 pieces of 8.33 px; 4 px is dropped; a segment drawn leftwards has orientation in [0, pi).
  const std::vector<Edgelet> e = CutSegments({{0, 0, 25, 0}, {0, 50, 4, 50}, {30, 10, 10, 10}}, 10, 5);
  ASSERT_EQ(e.size(), 5u);
  EXPECT_NEAR(e[0].x, 25.0 / 6, 1e-5);
  EXPECT_NEAR(e[1].x, 12.5, 1e-5);
  EXPECT_NEAR(e[2].x, 25.0 * 5 / 6, 1e-5);
  EXPECT_NEAR(e[3].x, 25.0, 1e-5);
  EXPECT_NEAR(e[4].x, 15.0, 1e-5);
  for (const Edgelet& x : e) EXPECT_NEAR(x.ori, 0.0, 1e-6);
  const std::vector<Edgelet> diag = CutSegments({{0, 10, 10, 0}}, 10, 5);
  ASSERT_EQ(diag.size(), 2u);
  EXPECT_NEAR(diag[0].ori, 3 * kPi / 4, 1e-6);
}

TEST(P04Edgelets, DyadicCutsAreNestedUnderScale) {
  // 60 px: spacing 15 px (level 2), the points at 1/4, 1/2, 3/4; 14 px and 30 px: the midpoint only.
  const std::vector<Edgelet> e = CutSegments({{0, 0, 60, 0}, {0, 20, 14, 20}, {0, 40, 30, 40}}, 10, 5, CutMode::kDyadic);
  ASSERT_EQ(e.size(), 5u);
  EXPECT_NEAR(e[0].x, 15, 1e-5);
  EXPECT_NEAR(e[1].x, 30, 1e-5);
  EXPECT_NEAR(e[2].x, 45, 1e-5);
  EXPECT_NEAR(e[3].x, 7, 1e-5);
  EXPECT_NEAR(e[4].x, 15, 1e-5);
  // The same segment at scales 0.7-1.9: every fraction of the coarser cut is a fraction of the finer one
  // (equal pieces change their count, 6 -> 8-12 pieces, and with it every place but the midpoint).
  for (const double scale : {0.7, 1.3, 1.5, 1.9}) {
    const double lengths[2] = {60, 60 * scale};
    std::vector<double> fractions[2];
    for (int k = 0; k < 2; ++k) {
      for (const Edgelet& x : CutSegments({{0, 0, float(lengths[k]), 0}}, 10, 5, CutMode::kDyadic)) {
        fractions[k].push_back(x.x / lengths[k]);
      }
    }
    const int coarse = fractions[0].size() <= fractions[1].size() ? 0 : 1;
    for (double t : fractions[coarse]) {
      const std::vector<double>& fine = fractions[1 - coarse];
      EXPECT_TRUE(std::any_of(fine.begin(), fine.end(), [&](double f) { return std::abs(f - t) < 1e-5; }))
          << scale << " " << t;
    }
    EXPECT_NE(CutSegments({{0, 0, 60, 0}}, 10, 5).size(), CutSegments({{0, 0, float(60 * scale), 0}}, 10, 5).size())
        << scale;
  }
}

// The search's grid of wedge queries gives WedgeCandidates' lists exactly (same edgelets, same order): 700
// edgelets in a 640 x 480 frame, half of them in a dense 60 x 60 patch (equal distances, cells crowded), 4000 seeded
// queries one- and two-sided at eps 0.02-0.7 with a random tenth skipped.
TEST(P04Search, WedgeIndexGivesTheLinearScansLists) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Edgelet> test;
  for (int i = 0; i < 350; ++i) test.push_back({640 * u(rng), 480 * u(rng), kPi * u(rng)});
  for (int i = 0; i < 350; ++i) test.push_back({300 + std::floor(60 * u(rng)), 200 + std::floor(60 * u(rng)), kPi * u(rng)});
  const WedgeIndex index(test, 20);
  size_t nonempty = 0;
  for (int q = 0; q < 4000; ++q) {
    const int from = int(rng() % test.size());
    const double direction = 2 * kPi * u(rng), eps = q % 4 == 0 ? 0.7 : 0.02 + 0.1 * u(rng);
    const bool both = q % 2 == 0;
    std::vector<char> skip(test.size(), 0);
    for (char& c : skip) c = u(rng) < 0.1;
    const std::vector<int> expected = WedgeCandidates(test, from, direction, eps, 10, both, skip);
    ASSERT_EQ(index.Candidates(from, direction, eps, 10, both, skip), expected) << q;
    nonempty += !expected.empty();
  }
  EXPECT_GT(nonempty, 2000u);
}

}  // namespace
}  // namespace perceptbench::p04
