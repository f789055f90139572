#include "methods/p14_gng/p14_gng.h"

#include <gtest/gtest.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>
#include <vector>

namespace perceptbench::p14 {
namespace {

using Eigen::Vector3f;
using nlohmann::json;

// A 9.3 cm square, 32 x 32 samples every 3 mm, tilted 0.3 rad about y, 0.8 m in front of the sensor.
std::vector<Vector3f> PlanePoints() {
  std::vector<Vector3f> points;
  for (int i = 0; i < 32; ++i) {
    for (int j = 0; j < 32; ++j) {
      const float x = -0.0465f + 0.003f * i, y = -0.0465f + 0.003f * j;
      points.emplace_back(x * std::cos(0.3f), y, 0.8f + x * std::sin(0.3f));
    }
  }
  return points;
}
const Vector3f kPlaneNormal(-std::sin(0.3f), 0.0f, std::cos(0.3f));
float PlaneDistance(const Vector3f& w) { return std::abs((w - Vector3f(0, 0, 0.8f)).dot(kPlaneNormal)); }

// 1000 points on a 5 cm sphere (Fibonacci lattice) centred 0.8 m in front of the sensor.
constexpr float kSphereR = 0.05f;
const Vector3f kSphereC(0, 0, 0.8f);
std::vector<Vector3f> SpherePoints(int n = 1000) {
  std::vector<Vector3f> points;
  const float golden = static_cast<float>(M_PI) * (3.0f - std::sqrt(5.0f));
  for (int i = 0; i < n; ++i) {
    const float z = 1.0f - 2.0f * (i + 0.5f) / n, r = std::sqrt(1.0f - z * z), phi = golden * i;
    points.push_back(kSphereC + kSphereR * Vector3f(r * std::cos(phi), r * std::sin(phi), z));
  }
  return points;
}
float SphereDistance(const Vector3f& w) { return std::abs((w - kSphereC).norm() - kSphereR); }

template <class Fn>
void ExpectOnSurface(const GngRun& run, Fn distance, double mean_limit, double max_limit) {
  ASSERT_FALSE(run.neurons.empty());
  double sum = 0.0, worst = 0.0;
  for (const Vector3f& w : run.neurons) {
    const double d = distance(w);
    sum += d;
    worst = std::max(worst, d);
  }
  EXPECT_LT(sum / run.neurons.size(), mean_limit);
  EXPECT_LT(worst, max_limit);
}

void PrintRun(const char* what, const GngRun& run) {
  std::printf("%s: h %.2f mm, %d epochs, %d nodes, %zu edges, %zu triangles, %d refine pts, gng %.1f ms, eps(G) mm:",
              what, run.spacing_m * 1e3, run.epochs, int(run.neurons.size()), run.edges.size(),
              run.triangles.size(), run.num_refine_points, run.times.Get("gng"));
  for (size_t i = 0; i < run.eps_history_m.size(); ++i) {
    if (i < 10 || i % 10 == 9) std::printf(" %.3f", run.eps_history_m[i] * 1e3);
  }
  std::printf("\n");
}

// eps(G) decreases over the epochs: no epoch more than 10% above the first, and the mean of the
// last five epochs below `ratio` x the mean of the first five.
bool Decreasing(const std::vector<double>& eps, double ratio) {
  if (eps.size() < 10) return false;
  for (size_t i = 1; i < eps.size(); ++i) {
    if (eps[i] > 1.1 * eps[0]) return false;
  }
  double head = 0.0, tail = 0.0;
  for (size_t i = 0; i < 5; ++i) head += eps[i] / 5.0;
  for (size_t i = eps.size() - 5; i < eps.size(); ++i) tail += eps[i] / 5.0;
  return tail < ratio * head;
}

TEST(ModifiedGngTest, PlaneNeuronsConvergeOntoTheSurfaceWithDecreasingEps) {
  ModifiedGngParams p;
  p.t_alpha_spacing = 0.0;  // run all epochs to see the curve
  p.max_epochs = 30;
  Result<GngRun> run = RunModifiedGng(PlanePoints(), p, 42);
  ASSERT_TRUE(run.ok()) << run.status().message();
  PrintRun("plane", run.value());
  EXPECT_NEAR(run->spacing_m, 0.003, 1e-5);
  ASSERT_EQ(run->eps_history_m.size(), 30u);
  EXPECT_TRUE(Decreasing(run->eps_history_m, 0.95));  // starts close: grid samples, flat
  ExpectOnSurface(run.value(), PlaneDistance, 0.1 * run->spacing_m, 0.5 * run->spacing_m);
  EXPECT_GT(run->neurons.size(), 30u);
  EXPECT_GT(run->triangles.size(), run->neurons.size() / 2);  // a meshed sheet
  EXPECT_EQ(run->num_nodes_history.back(), int(run->neurons.size()));
  EXPECT_EQ(run->num_edges_history.back(), int(run->edges.size()));
}

TEST(ModifiedGngTest, SphereNeuronsConvergeOntoTheSurfaceAndStopAtTAlpha) {
  ModifiedGngParams p;
  Result<GngRun> run = RunModifiedGng(SpherePoints(), p, 42);
  ASSERT_TRUE(run.ok()) << run.status().message();
  PrintRun("sphere", run.value());
  EXPECT_TRUE(run->reached_t_alpha);
  EXPECT_LT(run->eps_history_m.back(), p.t_alpha_spacing * run->spacing_m);
  // The default t_alpha (0.7 h) stops this clean sphere after ~2 epochs, still converging: loose
  // bounds here, tight ones after 30 epochs below.
  ExpectOnSurface(run.value(), SphereDistance, 0.5 * run->spacing_m, 3.0 * run->spacing_m);

  ModifiedGngParams longer = p;
  longer.t_alpha_spacing = 0.0;
  longer.max_epochs = 30;
  Result<GngRun> full = RunModifiedGng(SpherePoints(), longer, 42);
  ASSERT_TRUE(full.ok());
  PrintRun("sphere 30", full.value());
  EXPECT_TRUE(Decreasing(full->eps_history_m, 0.8));
  // Neurons are centroids of their patch: on a 5 cm sphere with ~1 cm patches they sit ~1 mm inside.
  ExpectOnSurface(full.value(), SphereDistance, 0.25 * run->spacing_m, 1.0 * run->spacing_m);
}

TEST(ModifiedGngTest, ConsistencyCheckKeepsEveryNeuronWithinTBetaOfTheInput) {
  // A bowl-like concave cap: neurons attracted into the hollow must not survive an epoch.
  std::vector<Vector3f> points;
  for (const Vector3f& q : SpherePoints(1600)) {
    if (q.z() > kSphereC.z() + 0.01f) points.push_back(q);  // the far cap, concave seen from the sensor
  }
  for (const double t_beta : {3.0, 1.0}) {
    ModifiedGngParams p;
    p.t_beta_spacing = t_beta;
    p.max_epochs = 5;
    p.t_alpha_spacing = 0.0;
    Result<GngRun> run = RunModifiedGng(points, p, 3);
    ASSERT_TRUE(run.ok());
    for (const Vector3f& w : run->neurons) {
      float best = 1e9f;
      for (const Vector3f& q : points) best = std::min(best, (w - q).norm());
      EXPECT_LE(best, t_beta * run->spacing_m + 1e-6) << "t_beta " << t_beta;
    }
  }
}

TEST(ModifiedGngTest, SameSeedGivesIdenticalNetworksOtherSeedsDiffer) {
  ModifiedGngParams p;
  p.max_epochs = 8;
  Result<GngRun> a = RunModifiedGng(SpherePoints(), p, 11);
  Result<GngRun> b = RunModifiedGng(SpherePoints(), p, 11);
  Result<GngRun> c = RunModifiedGng(SpherePoints(), p, 12);
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  EXPECT_EQ(a->neurons, b->neurons);
  EXPECT_EQ(a->edges, b->edges);
  EXPECT_EQ(a->triangles, b->triangles);
  EXPECT_EQ(a->eps_history_m, b->eps_history_m);
  EXPECT_EQ(a->mean_shortest_path_m, b->mean_shortest_path_m);
  EXPECT_NE(a->neurons, c->neurons);
}

TEST(ModifiedGngTest, NoiseAndRefinementSwitchesChangeTheRun) {
  ModifiedGngParams p;
  p.max_epochs = 5;
  p.t_alpha_spacing = 0.0;
  ModifiedGngParams quiet = p;
  quiet.noise_each_epoch = false;
  quiet.refine = false;
  Result<GngRun> a = RunModifiedGng(SpherePoints(), p, 5);
  Result<GngRun> b = RunModifiedGng(SpherePoints(), quiet, 5);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_NE(a->neurons, b->neurons);
  EXPECT_EQ(b->num_refine_points, 0);
  // Without noise and refinement each epoch fires exactly the |P| points.
  EXPECT_EQ(b->signals, 5LL * 1000);
}

TEST(ModifiedGngTest, RefinementSetIsTheHighCurvaturePoints) {
  // A box corner: three perpendicular 3 mm-sampled faces; only points near the folds are refined.
  std::vector<Vector3f> points;
  for (int i = 0; i < 20; ++i) {
    for (int j = 0; j < 20; ++j) {
      const float a = 0.003f * i, b = 0.003f * j;
      points.emplace_back(a, b, 0.8f);
      if (i > 0) points.emplace_back(a, 0.0f, 0.8f + b + 0.003f);
      if (i > 0 && j > 0) points.emplace_back(0.0f, a, 0.8f + b + 0.003f);
    }
  }
  ModifiedGngParams p;
  p.max_epochs = 1;
  Result<GngRun> run = RunModifiedGng(points, p, 1);
  ASSERT_TRUE(run.ok());
  EXPECT_GT(run->num_refine_points, 20);
  EXPECT_LT(run->num_refine_points, int(points.size()) / 2);
  Result<GngRun> plane = RunModifiedGng(PlanePoints(), p, 1);
  ASSERT_TRUE(plane.ok());
  EXPECT_EQ(plane->num_refine_points, 0);
}

TEST(FritzkeGngTest, GrowsToMaxNeuronsOnTheSphereSurface) {
  FritzkeGngParams p;
  Result<GngRun> run = RunFritzkeGng(SpherePoints(), p, 42);
  ASSERT_TRUE(run.ok()) << run.status().message();
  PrintRun("fritzke sphere", run.value());
  EXPECT_EQ(int(run->neurons.size()), p.max_neurons);
  // lambda = 100 signals per insertion from 2 neurons: 9800 signals, i.e. 10 epochs of 1000.
  EXPECT_EQ(run->signals, 9800);
  EXPECT_EQ(run->epochs, 10);
  EXPECT_EQ(run->eps_history_m.size(), 10u);
  EXPECT_TRUE(Decreasing(run->eps_history_m, 0.8));
  ExpectOnSurface(run.value(), SphereDistance, 0.3 * run->spacing_m, 3.0 * run->spacing_m);
}

TEST(P14GngReconstructorTest, ResultCarriesGraphTrianglesApspAndTraces) {
  Result<std::unique_ptr<SurfaceReconstructor>> m = ModifiedGngReconstructor::Create(json::object());
  ASSERT_TRUE(m.ok()) << m.status().message();
  pcl::PointCloud<pcl::PointXYZRGB> cloud;
  for (const Vector3f& q : PlanePoints()) {
    pcl::PointXYZRGB p;
    p.x = q.x(), p.y = q.y(), p.z = q.z();
    cloud.push_back(p);
  }
  Sample s;
  s.id = "plane";
  s.seed = 9;
  s.cloud = std::make_shared<const pcl::PointCloud<pcl::PointXYZRGB>>(std::move(cloud));
  const ReconstructionResult r = m.value()->Reconstruct(s);
  ASSERT_TRUE(r.status.ok()) << r.status.message();
  EXPECT_TRUE(r.mesh.Validate().ok());
  EXPECT_FALSE(r.mesh.triangles.empty());
  EXPECT_FALSE(r.edges.empty());
  ASSERT_EQ(r.vertex_values.size(), r.mesh.vertices.size());
  for (float v : r.vertex_values) EXPECT_GT(v, 0.0f);
  ASSERT_TRUE(r.traces.count("eps_g") && r.traces.count("num_nodes") && r.traces.count("num_edges"));
  EXPECT_EQ(r.traces.at("num_nodes").back(), double(r.mesh.vertices.size()));
  EXPECT_EQ(r.traces.at("num_edges").back(), double(r.edges.size()));
  for (const Eigen::Vector3i& t : r.mesh.triangles) {  // facing the sensor at the origin
    const Vector3f& a = r.mesh.vertices[t[0]];
    EXPECT_LT((r.mesh.vertices[t[1]] - a).cross(r.mesh.vertices[t[2]] - a).dot(a), 0.0f);
  }
  for (const char* stage : {"sanitize", "preprocess", "gng", "triangles", "apsp"}) EXPECT_TRUE(r.times.Has(stage));
  // Equal to the free function with the sample's seed.
  Result<GngRun> direct = RunModifiedGng(PlanePoints(), ModifiedGngParams(), 9);
  ASSERT_TRUE(direct.ok());
  EXPECT_EQ(direct->neurons, r.mesh.vertices);
}

TEST(P14GngParamsTest, InvalidValuesNameTheField) {
  Result<std::unique_ptr<SurfaceReconstructor>> bad = ModifiedGngReconstructor::Create(json{{"eps_n", 0.5}});
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("eps_n"), std::string::npos) << bad.status().message();
  bad = ModifiedGngReconstructor::Create(json{{"min_epochs", 200}});
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("min_epochs"), std::string::npos);
  bad = FritzkeGngReconstructor::Create(json{{"lambda", 0}});
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("lambda"), std::string::npos);
  bad = ModifiedGngReconstructor::Create(json{{"error_measure", "manhattan"}});
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("squared_distance"), std::string::npos);
}

TEST(P14GngParamsTest, DegenerateInputIsAnErrorNotACrash) {
  std::vector<Vector3f> same(50, Vector3f(0.1f, 0.2f, 0.9f));
  EXPECT_FALSE(RunModifiedGng(same, ModifiedGngParams(), 1).ok());
  EXPECT_FALSE(RunFritzkeGng(same, FritzkeGngParams(), 1).ok());
  EXPECT_FALSE(RunModifiedGng(std::vector<Vector3f>(5, Vector3f::Zero()), ModifiedGngParams(), 1).ok());
}

}  // namespace
}  // namespace perceptbench::p14
