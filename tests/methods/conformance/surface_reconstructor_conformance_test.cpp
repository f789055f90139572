// Conformance suite of the surface-reconstruction family: the same checks over every registered
// SurfaceReconstructor. A new method registered in RegisterBuiltinMethods is picked up without edits.
#include <gtest/gtest.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "experiments/evaluators/geometry_metrics.h"
#include "methods/register_builtin.h"
#include "tests/methods/conformance/conformance_data.h"

namespace perceptbench {
namespace {

using nlohmann::json;

std::vector<std::string> ReconstructorNames() { return testing::BuiltinRegistries().surface_reconstructors.Names(); }

// The views are noise-free renders, so their finite points ARE the visible true surface.
constexpr double kMaxMeanVertexToSurfaceM = 0.003;   // accuracy: mean vertex-to-surface distance, 3 mm
constexpr double kMaxMeanSurfaceToVertexM = 0.015;   // completeness: mean surface-to-nearest-vertex, 15 mm
                                                     // (admits a GNG with ~1-2 cm neuron spacing)

void ExpectSameSurfaceResult(const ReconstructionResult& a, const ReconstructionResult& b, const std::string& what) {
  EXPECT_EQ(a.status.code(), b.status.code()) << what;
  EXPECT_EQ(a.status.message(), b.status.message()) << what;
  EXPECT_EQ(a.mesh.vertices, b.mesh.vertices) << what;
  EXPECT_EQ(a.mesh.triangles, b.mesh.triangles) << what;
  EXPECT_EQ(a.mesh.normals, b.mesh.normals) << what;
  EXPECT_EQ(a.edges, b.edges) << what;
  EXPECT_EQ(a.vertex_values, b.vertex_values) << what;
  EXPECT_EQ(a.traces, b.traces) << what;
}

std::vector<Eigen::Vector3d> FinitePoints(const pcl::PointCloud<pcl::PointXYZRGB>& cloud) {
  std::vector<Eigen::Vector3d> points;
  for (const auto& p : cloud) {
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) points.emplace_back(p.x, p.y, p.z);
  }
  return points;
}

class SurfaceReconstructorApiConformanceTest : public ::testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<SurfaceReconstructor> Make(const json& params = json::object()) const {
    Result<std::unique_ptr<SurfaceReconstructor>> m =
        testing::BuiltinRegistries().surface_reconstructors.Create(GetParam(), params);
    EXPECT_TRUE(m.ok()) << m.status().message();
    return m.ok() ? std::move(m).value() : nullptr;
  }
};

class SurfaceReconstructorConformanceTest : public SurfaceReconstructorApiConformanceTest {
 protected:
  void SetUp() override {
    const auto& data = testing::ConformanceViews();
    ASSERT_TRUE(data.ok()) << "rendering the conformance views failed: " << data.status().message();
    for (const auto& v : data.value().held_out) views_.push_back(v.labeled.sample);
  }
  std::vector<Sample> views_;
};

TEST_P(SurfaceReconstructorApiConformanceTest, ReportsItsRegisteredName) {
  auto m = Make();
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->Name(), GetParam());
}

TEST_P(SurfaceReconstructorConformanceTest, ReconstructsTheVisibleSurface) {
  auto m = Make();
  ASSERT_NE(m, nullptr);
  for (const Sample& view : views_) {
    const ReconstructionResult r = m->Reconstruct(view);
    ASSERT_TRUE(r.status.ok()) << view.id << ": " << r.status.message();
    ASSERT_FALSE(r.mesh.vertices.empty()) << view.id;
    const Status valid = r.mesh.Validate();
    EXPECT_TRUE(valid.ok()) << view.id << ": " << valid.message();
    for (const Eigen::Vector2i& e : r.edges) {
      EXPECT_TRUE(e[0] >= 0 && e[0] < e[1] && e[1] < int(r.mesh.vertices.size())) << view.id << ": bad edge";
    }
    EXPECT_TRUE(std::is_sorted(r.edges.begin(), r.edges.end(), [](const Eigen::Vector2i& a, const Eigen::Vector2i& b) {
      return a[0] != b[0] ? a[0] < b[0] : a[1] < b[1];
    })) << view.id << ": edges not sorted";
    EXPECT_TRUE(r.vertex_values.empty() || r.vertex_values.size() == r.mesh.vertices.size()) << view.id;
    for (const auto& [name, trace] : r.traces) {
      for (double x : trace) EXPECT_TRUE(std::isfinite(x)) << view.id << ": trace " << name;
    }

    std::vector<Eigen::Vector3d> vertices;
    for (const auto& v : r.mesh.vertices) vertices.push_back(v.cast<double>());
    Result<evaluators::PointSetDistances> d = evaluators::ComputePointSetDistances(vertices, FinitePoints(*view.cloud));
    ASSERT_TRUE(d.ok()) << d.status().message();
    EXPECT_LT(d->mean_a_to_b, kMaxMeanVertexToSurfaceM) << view.id << ": vertices off the surface";
    EXPECT_LT(d->mean_b_to_a, kMaxMeanSurfaceToVertexM) << view.id << ": surface not covered";
    EXPECT_FALSE(r.times.stages.empty()) << "no stage times recorded";
  }
}

TEST_P(SurfaceReconstructorConformanceTest, IsDeterministic) {
  auto a = Make();
  auto b = Make();
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  for (const Sample& view : views_) {
    const ReconstructionResult first = a->Reconstruct(view);
    ExpectSameSurfaceResult(first, a->Reconstruct(view), view.id + " twice");
    ExpectSameSurfaceResult(first, b->Reconstruct(view), view.id + " other instance");
  }
}

TEST_P(SurfaceReconstructorConformanceTest, ConcurrentReconstructMatchesSequential) {
  auto m = Make();
  ASSERT_NE(m, nullptr);
  std::vector<ReconstructionResult> sequential;
  for (const auto& v : views_) sequential.push_back(m->Reconstruct(v));
  std::vector<ReconstructionResult> parallel(views_.size());
  std::vector<std::thread> threads;
  for (int w = 0; w < 2; ++w) {
    threads.emplace_back([&, w] {
      for (size_t i = w; i < views_.size(); i += 2) parallel[i] = m->Reconstruct(views_[i]);
    });
  }
  for (auto& t : threads) t.join();
  for (size_t i = 0; i < views_.size(); ++i) ExpectSameSurfaceResult(sequential[i], parallel[i], views_[i].id);
}

TEST_P(SurfaceReconstructorApiConformanceTest, UnusableCloudsGiveAnErrorStatusNotACrash) {
  auto m = Make();
  ASSERT_NE(m, nullptr);
  for (const Sample& s : testing::UnusableSamples()) {
    const ReconstructionResult r = m->Reconstruct(s);
    EXPECT_FALSE(r.status.ok()) << s.id << " gave " << r.mesh.vertices.size() << " vertices";
    EXPECT_TRUE(r.mesh.vertices.empty()) << s.id;
    EXPECT_TRUE(r.mesh.triangles.empty()) << s.id;
    EXPECT_TRUE(r.edges.empty()) << s.id;
    EXPECT_FALSE(r.status.message().empty()) << s.id;
  }
}

TEST_P(SurfaceReconstructorApiConformanceTest, ParamsSurviveAJsonRoundTrip) {
  auto m = Make();
  ASSERT_NE(m, nullptr);
  const json params = m->ParamsJson();
  ASSERT_TRUE(params.is_object()) << params.dump();
  Result<std::unique_ptr<SurfaceReconstructor>> again =
      testing::BuiltinRegistries().surface_reconstructors.Create(GetParam(), json::parse(params.dump()));
  ASSERT_TRUE(again.ok()) << again.status().message();
  EXPECT_EQ(again.value()->ParamsJson(), params);
}

TEST_P(SurfaceReconstructorApiConformanceTest, InvalidParamsAreRejectedNamingTheField) {
  const auto& registry = testing::BuiltinRegistries().surface_reconstructors;
  Result<std::unique_ptr<SurfaceReconstructor>> r = registry.Create(GetParam(), json{{"no_such_param_xyz", 1}});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("no_such_param_xyz"), std::string::npos) << r.status().message();
  EXPECT_FALSE(registry.Create(GetParam(), json(3.5)).ok());
  auto m = Make();
  ASSERT_NE(m, nullptr);
  const json defaults = m->ParamsJson();
  for (auto it = defaults.begin(); it != defaults.end(); ++it) {
    json wrong = defaults;
    wrong[it.key()] = it.value().is_string() ? json(12345) : json("wrong_type");
    Result<std::unique_ptr<SurfaceReconstructor>> bad = registry.Create(GetParam(), wrong);
    ASSERT_FALSE(bad.ok()) << it.key() << " accepted " << wrong[it.key()].dump();
    EXPECT_EQ(bad.status().code(), StatusCode::kInvalidInput) << it.key();
    EXPECT_NE(bad.status().message().find(it.key()), std::string::npos) << bad.status().message();
  }
}

TEST_P(SurfaceReconstructorApiConformanceTest, UnknownMethodNamesListTheValidOnes) {
  Result<std::unique_ptr<SurfaceReconstructor>> r =
      testing::BuiltinRegistries().surface_reconstructors.Create(GetParam() + "_typo", json());
  ASSERT_FALSE(r.ok());
  for (const std::string& name : ReconstructorNames()) {
    EXPECT_NE(r.status().message().find(name), std::string::npos) << r.status().message();
  }
}

std::string SurfaceParamName(const ::testing::TestParamInfo<std::string>& info) { return info.param; }
INSTANTIATE_TEST_SUITE_P(AllSurfaceReconstructors, SurfaceReconstructorApiConformanceTest,
                         ::testing::ValuesIn(ReconstructorNames()), SurfaceParamName);
INSTANTIATE_TEST_SUITE_P(AllSurfaceReconstructors, SurfaceReconstructorConformanceTest,
                         ::testing::ValuesIn(ReconstructorNames()), SurfaceParamName);

}  // namespace
}  // namespace perceptbench
