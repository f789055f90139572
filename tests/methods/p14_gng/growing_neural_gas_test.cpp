#include "methods/p14_gng/growing_neural_gas.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace perceptbench::p14 {
namespace {

using Eigen::Vector3f;

Eigen::AlignedBox3f UnitBox() { return Eigen::AlignedBox3f(Vector3f(-1, -1, -1), Vector3f(1, 1, 1)); }

TEST(GrowingNeuralGasTest, GridNearestTwoMatchesBruteForceThroughMovesAndRemovals) {
  GngConfig config;
  GrowingNeuralGas gng(config, UnitBox(), /*surface_area_hint_m2=*/4.0);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<int> ids;
  for (int i = 0; i < 300; ++i) ids.push_back(gng.AddNeuron(Vector3f(u(rng), u(rng), 0.3f * u(rng))));
  for (int i = 0; i + 1 < 300; i += 2) gng.Connect(ids[i], ids[i + 1]);
  auto brute = [&](const Vector3f& p) {
    int b1 = -1, b2 = -1;
    float d1 = 1e30f, d2 = 1e30f;
    for (int id = 0; id < gng.IdLimit(); ++id) {
      if (!gng.Alive(id)) continue;
      const float d = (gng.Position(id) - p).squaredNorm();
      if (d < d1) {
        b2 = b1, d2 = d1, b1 = id, d1 = d;
      } else if (d < d2) {
        b2 = id, d2 = d;
      }
    }
    return std::make_pair(b1, b2);
  };
  for (int round = 0; round < 4; ++round) {
    for (int q = 0; q < 500; ++q) {
      const Vector3f p(u(rng), u(rng), u(rng));
      EXPECT_EQ(gng.NearestTwo(p), brute(p)) << "round " << round << " query " << q;
    }
    // Adapt moves neurons across cells; removals shrink the grid (rebuild at half the count).
    for (int s = 0; s < 200; ++s) gng.Adapt(Vector3f(u(rng), u(rng), 0.1f * u(rng)));
    for (int k = 0; k < 60 && gng.NumNeurons() > 10; ++k) {
      for (int id = 0; id < gng.IdLimit(); ++id) {
        if (gng.Alive(id)) {
          gng.RemoveNeuron(id);
          break;
        }
      }
    }
  }
  // A query outside the grid's box falls back to a scan and still answers exactly.
  const Vector3f far(5, 5, 5);
  EXPECT_EQ(gng.NearestTwo(far), brute(far));
}

// Hand-built graph: A(0,0,0) - B(1,0,0) age 3, A - C(0,1,0) age a_max, B - D(2,0,0) age a_max.
struct SmallGraph {
  GngConfig config;
  GrowingNeuralGas gng;
  int a, b, c, d;
  SmallGraph() : config(), gng(config, UnitBox(), 1.0) {
    a = gng.AddNeuron(Vector3f(0, 0, 0));
    b = gng.AddNeuron(Vector3f(1, 0, 0));
    c = gng.AddNeuron(Vector3f(0, 1, 0));
    d = gng.AddNeuron(Vector3f(1, 1, 0));  // inside the box; nearest to nothing below
    gng.Connect(a, b, 3);
    gng.Connect(a, c, config.a_max);
    gng.Connect(b, d, config.a_max);
  }
};

TEST(GrowingNeuralGasTest, AdaptAgesTheWinnersEdgesDeletesOldOnesAndTheirIsolatedNeurons) {
  SmallGraph g;
  // Signal near A: winner A, second B (0.9 away; C is 1.005 away).
  const Vector3f p(0.1f, 0, 0);
  const GrowingNeuralGas::AdaptOutcome out = g.gng.Adapt(p);
  EXPECT_EQ(out.winner, g.a);
  EXPECT_EQ(out.second, g.b);
  // A-C aged to a_max + 1 > a_max: deleted, and C (no edge left) removed.
  EXPECT_EQ(out.edges_removed, 1);
  EXPECT_EQ(out.neurons_removed, 1);
  EXPECT_FALSE(g.gng.Alive(g.c));
  EXPECT_FALSE(g.gng.Connected(g.a, g.c));
  // A-B aged to 4, then reset to 0 by step 9 (winner and second are connected).
  EXPECT_EQ(g.gng.EdgeAge(g.a, g.b), 0);
  // B-D is not an edge of the winner: not aged, kept.
  EXPECT_EQ(g.gng.EdgeAge(g.b, g.d), g.config.a_max);
  EXPECT_EQ(g.gng.NumNeurons(), 3);
  EXPECT_EQ(g.gng.NumEdges(), 2);
  // Step 7: squared distance 0.01; step 8: A moves eps_b, its neighbour B moves eps_n towards p.
  EXPECT_NEAR(g.gng.Error(g.a), 0.01, 1e-7);
  EXPECT_NEAR(g.gng.Position(g.a).x(), 0.2f * 0.1f, 1e-7);
  EXPECT_NEAR(g.gng.Position(g.b).x(), 1.0f + 0.006f * (0.1f - 1.0f), 1e-7);
  EXPECT_EQ(g.gng.Position(g.d), Vector3f(1, 1, 0));
}

TEST(GrowingNeuralGasTest, AdaptCreatesTheWinnerSecondEdgeAndKeepsNeuronsThatStillHaveEdges) {
  SmallGraph g;
  // Signal between C and D: winner C (0.45), second D (0.55); C's only edge A-C ages out.
  const auto out = g.gng.Adapt(Vector3f(0.45f, 1.0f, 0));
  EXPECT_EQ(out.winner, g.c);
  EXPECT_EQ(out.second, g.d);
  EXPECT_EQ(g.gng.EdgeAge(g.c, g.d), 0);  // created
  EXPECT_FALSE(g.gng.Connected(g.a, g.c));
  EXPECT_EQ(out.edges_removed, 1);
  EXPECT_EQ(out.neurons_removed, 0);  // A keeps A-B
  EXPECT_TRUE(g.gng.Alive(g.a));
  EXPECT_EQ(g.gng.NumNeurons(), 4);
}

TEST(GrowingNeuralGasTest, RemovingANeuronRemovesItsEdgesAndNeighboursLeftIsolated) {
  SmallGraph g;
  EXPECT_EQ(g.gng.RemoveNeuron(g.a), 2);  // A and C (its only edge was to A); B keeps B-D
  EXPECT_FALSE(g.gng.Alive(g.a));
  EXPECT_FALSE(g.gng.Alive(g.c));
  EXPECT_TRUE(g.gng.Alive(g.b));
  EXPECT_EQ(g.gng.NumEdges(), 1);
  // Ids are reused.
  const int e = g.gng.AddNeuron(Vector3f(0.5f, 0.5f, 0));
  EXPECT_TRUE(e == g.a || e == g.c);
}

TEST(GrowingNeuralGasTest, InsertionSplitsTheEdgeToTheWorstNeighbourAndScalesErrors) {
  GngConfig config;
  GrowingNeuralGas gng(config, UnitBox(), 1.0);
  const int q = gng.AddNeuron(Vector3f(0, 0, 0), 8.0);
  const int f = gng.AddNeuron(Vector3f(0.8f, 0, 0), 2.0);
  const int o = gng.AddNeuron(Vector3f(0, 0.8f, 0), 1.0);
  gng.Connect(q, f);
  gng.Connect(q, o);
  EXPECT_EQ(gng.MaxErrorNeuron(), q);
  const int r = gng.InsertAtMaxError();
  ASSERT_GE(r, 0);
  EXPECT_TRUE(gng.Position(r).isApprox(Vector3f(0.4f, 0, 0)));
  EXPECT_FALSE(gng.Connected(q, f));
  EXPECT_TRUE(gng.Connected(q, r));
  EXPECT_TRUE(gng.Connected(r, f));
  EXPECT_TRUE(gng.Connected(q, o));
  EXPECT_DOUBLE_EQ(gng.Error(q), 4.0);  // alpha = 0.5
  EXPECT_DOUBLE_EQ(gng.Error(f), 1.0);
  EXPECT_DOUBLE_EQ(gng.Error(r), 4.0);
  EXPECT_EQ(gng.NumNeurons(), 4);
  EXPECT_EQ(gng.NumEdges(), 3);
}

TEST(GrowingNeuralGasTest, InsertionStopsAtMaxNeurons) {
  GngConfig config;
  config.max_neurons = 2;
  GrowingNeuralGas gng(config, UnitBox(), 1.0);
  const int a = gng.AddNeuron(Vector3f(0, 0, 0), 1.0);
  const int b = gng.AddNeuron(Vector3f(0.5f, 0, 0), 0.5);
  gng.Connect(a, b);
  EXPECT_EQ(gng.InsertAtMaxError(), -1);
  EXPECT_EQ(gng.NumNeurons(), 2);
}

TEST(GrowingNeuralGasTest, ErrorDecayIsExactOverManySteps) {
  GngConfig config;
  GrowingNeuralGas gng(config, UnitBox(), 1.0);
  const int a = gng.AddNeuron(Vector3f(0, 0, 0), 1.0);
  const int b = gng.AddNeuron(Vector3f(0.5f, 0, 0), 3.0);
  gng.DecayErrors();
  EXPECT_DOUBLE_EQ(gng.Error(a), config.d);
  for (int i = 1; i < 80000; ++i) gng.DecayErrors();  // passes the renormalisation threshold
  const double expected = std::pow(config.d, 80000);
  EXPECT_NEAR(gng.Error(a) / expected, 1.0, 1e-9);
  EXPECT_NEAR(gng.Error(b) / gng.Error(a), 3.0, 1e-9);
  EXPECT_EQ(gng.MaxErrorNeuron(), b);
}

TEST(GrowingNeuralGasTest, RemoveNeuronsIfIsTheConsistencyCheck) {
  // A chain 0-1-2-3 along x plus 4 hanging off 3; remove every neuron with x > 0.6.
  GngConfig config;
  GrowingNeuralGas gng(config, UnitBox(), 1.0);
  std::vector<int> id;
  for (float x : {0.0f, 0.2f, 0.4f, 0.7f, 0.9f}) id.push_back(gng.AddNeuron(Vector3f(x, 0, 0)));
  for (int i = 0; i < 4; ++i) gng.Connect(id[i], id[i + 1]);
  EXPECT_EQ(gng.RemoveNeuronsIf([](const Vector3f& w) { return w.x() > 0.6f; }), 2);
  EXPECT_EQ(gng.NumNeurons(), 3);
  EXPECT_EQ(gng.NumEdges(), 2);
  // Removing the middle of the chain 0-1-2 leaves 0 and 2 without an edge: they go too.
  EXPECT_EQ(gng.RemoveNeuronsIf([](const Vector3f& w) { return std::abs(w.x() - 0.2f) < 1e-6f; }), 3);
  EXPECT_EQ(gng.NumNeurons(), 0);
}

TEST(GrowingNeuralGasTest, ExportIsCompactAndSorted) {
  SmallGraph g;
  g.gng.RemoveNeuron(g.c);  // A keeps A-B
  std::vector<Vector3f> pos;
  std::vector<Eigen::Vector2i> edges;
  std::vector<int> ids;
  g.gng.Export(&pos, &edges, &ids);
  ASSERT_EQ(pos.size(), 3u);
  EXPECT_EQ(ids, (std::vector<int>{g.a, g.b, g.d}));
  ASSERT_EQ(edges.size(), 2u);
  EXPECT_EQ(edges[0], Eigen::Vector2i(0, 1));
  EXPECT_EQ(edges[1], Eigen::Vector2i(1, 2));
}

}  // namespace
}  // namespace perceptbench::p14
