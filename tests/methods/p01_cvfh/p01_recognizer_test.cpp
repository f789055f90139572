// The p01 pipeline on the conformance views (ball, torus, bowl, mug; 42 training views each):
// registered names and params, self-recognition of training views, held-out accuracy, the roll of
// a rolled held-out view, N = 5 vs 10 and the stage times.
#include "methods/p01_cvfh/p01_recognizer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "experiments/evaluators/pose_metrics.h"
#include "methods/register_builtin.h"
#include "tests/methods/conformance/conformance_data.h"
#include "tests/support/test_support.h"

namespace perceptbench::p01 {
namespace {

using nlohmann::json;
using test_support::kPi;

const testing::ConformanceData& Data() {
  const auto& data = testing::ConformanceViews();
  PB_CHECK(data.ok()) << data.status().message();
  return data.value();
}

std::unique_ptr<PoseEstimator> Trained(const std::string& name, const json& params = json::object()) {
  Registries registries;
  RegisterBuiltinMethods(registries);
  Result<std::unique_ptr<PoseEstimator>> m = registries.pose_estimators.Create(name, params);
  EXPECT_TRUE(m.ok()) << m.status().message();
  if (!m.ok()) return nullptr;
  const Status s = m.value()->Train(Data().PoseTraining());
  EXPECT_TRUE(s.ok()) << s.message();
  return s.ok() ? std::move(m).value() : nullptr;
}

const CadModel& ModelOf(const std::string& id) {
  for (const CadModel& m : Data().models) {
    if (m.id == id) return m;
  }
  PB_CHECK(false) << id;
  return Data().models.front();
}

evaluators::ModelPoints PointsOf(const CadModel& model) {
  evaluators::ModelPoints points;
  const auto& v = model.mesh->vertices;
  const size_t step = std::max<size_t>(1, v.size() / 1000);
  for (size_t i = 0; i < v.size(); i += step) points.push_back(v[i].cast<double>());
  return points;
}

TEST(P01RecognizerTest, RegisteredNamesAndDescriptorSpecificParams) {
  Registries registries;
  RegisterBuiltinMethods(registries);
  for (const char* name : {"p01_cvfh", "p01_vfh", "p01_our_cvfh", "p01_esf"}) {
    Result<std::unique_ptr<PoseEstimator>> m = registries.pose_estimators.Create(name, json::object());
    ASSERT_TRUE(m.ok()) << name << ": " << m.status().message();
    EXPECT_EQ(m.value()->Name(), name);
    const json p = m.value()->ParamsJson();
    EXPECT_EQ(p.at("num_candidates"), 10) << name;
    EXPECT_EQ(p.at("voxel_leaf_m"), 0.005) << name;
    EXPECT_EQ(p.at("roll_peak_fraction"), 0.9) << name;
    EXPECT_EQ(p.at("roll_band_deg"), 12.0) << name;
    EXPECT_EQ(p.at("inlier_distance_m"), 0.01) << name;
    const bool has_regions = std::string(name) == "p01_cvfh" || std::string(name) == "p01_our_cvfh";
    EXPECT_EQ(p.contains("regions"), has_regions) << name;
    EXPECT_EQ(p.contains("vfh_normalize_bins"), std::string(name) == "p01_vfh") << name;
    EXPECT_EQ(p.contains("esf_seed"), std::string(name) == "p01_esf") << name;
  }
  const json cvfh = registries.pose_estimators.Create("p01_cvfh", json::object()).value()->ParamsJson();
  EXPECT_EQ(cvfh.at("regions").at("region_angle_deg"), 10.0);
  EXPECT_EQ(cvfh.at("regions").at("region_distance_m"), 0.015);
  EXPECT_EQ(cvfh.at("regions").at("normalize_bins"), false);
  // A key of another descriptor is unknown here.
  Result<std::unique_ptr<PoseEstimator>> bad = registries.pose_estimators.Create("p01_vfh", json{{"regions", json::object()}});
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("regions: unknown key"), std::string::npos) << bad.status().message();
  bad = registries.pose_estimators.Create("p01_cvfh", json{{"regions", {{"region_angle_deg", 120.0}}}});
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("regions.region_angle_deg"), std::string::npos) << bad.status().message();
  EXPECT_FALSE(registries.pose_estimators.Create("p01_cvfh", json{{"num_candidates", 0}}).ok());
}

TEST(P01RecognizerTest, ATrainingViewIsAmongItsOwnCandidatesWithItsPose) {
  // Every training view kept (a symmetric duplicate would be represented by another view).
  auto m = Trained("p01_cvfh", json{{"remove_symmetric_views", false}});
  ASSERT_NE(m, nullptr);
  for (size_t i : {5u, 42u + 10u, 3 * 42u + 20u}) {  // a ball, a torus and a mug view
    const testing::ConformanceView& v = Data().training[i];
    const RecognitionResult r = m->Recognize(v.labeled.sample);
    ASSERT_TRUE(r.status.ok()) << r.status.message();
    ASSERT_FALSE(r.hypotheses.empty());
    const CadModel& model = ModelOf(v.model_id);
    EXPECT_EQ(r.hypotheses.front().model_id, v.model_id) << v.labeled.sample.id;
    const double best_adi = evaluators::Adi(r.hypotheses.front().T_cam_obj, v.T_cam_obj, PointsOf(model));
    EXPECT_LT(best_adi, 0.1 * model.mesh->Diameter()) << v.labeled.sample.id;
    // Its own database entry matches at Eq. 7 distance 0 and, with roll 0 and ICP, gives its pose.
    bool found = false;
    for (const Hypothesis& h : r.hypotheses) {
      if (h.attributes.at("nearest_view") != v.labeled.sample.id) continue;
      found = true;
      EXPECT_EQ(h.attributes.at("distance"), "0") << v.labeled.sample.id;
      EXPECT_LT(evaluators::Adi(h.T_cam_obj, v.T_cam_obj, PointsOf(model)), 0.002) << v.labeled.sample.id;
    }
    EXPECT_TRUE(found) << v.labeled.sample.id << ": its own view is not among the candidates";
  }
}

TEST(P01RecognizerTest, HeldOutViewsAreRecognisedWithAccuratePosesAndStageTimes) {
  for (const char* name : {"p01_cvfh", "p01_vfh"}) {
    auto m = Trained(name);
    ASSERT_NE(m, nullptr);
    for (const testing::ConformanceView& v : Data().held_out) {
      const RecognitionResult r = m->Recognize(v.labeled.sample);
      ASSERT_TRUE(r.status.ok()) << r.status.message();
      ASSERT_EQ(r.hypotheses.size(), 10u) << name << " keeps N = 10 candidates";
      const Hypothesis& best = r.hypotheses.front();
      const CadModel& model = ModelOf(v.model_id);
      const double adi = evaluators::Adi(best.T_cam_obj, v.T_cam_obj, PointsOf(model));
      std::cout << "[p01 " << name << "] " << v.labeled.sample.id << ": best " << best.model_id << " ("
                << best.attributes.at("inliers") << " inliers, roll " << best.attributes.at("roll_deg")
                << " deg), ADI " << adi * 1000 << " mm = " << adi / model.mesh->Diameter()
                << " d; times normals " << r.times.Get("normals") << " descriptor " << r.times.Get("descriptor")
                << " search " << r.times.Get("search") << " crh " << r.times.Get("crh") << " icp "
                << r.times.Get("icp") << " ms\n";
      // The conformance suite's criterion (ADI < 0.2 d; held-out views lie ~20 degrees from the
      // nearest training view). The printed ADI is the measured accuracy.
      EXPECT_EQ(best.model_id, v.model_id) << name << " " << v.labeled.sample.id;
      EXPECT_LT(adi, 0.2 * model.mesh->Diameter()) << name << " " << v.labeled.sample.id;
      for (const char* stage : {"normals", "descriptor", "search", "crh", "icp"}) {
        EXPECT_TRUE(r.times.Has(stage)) << stage;
      }
    }
  }
}

TEST(P01RecognizerTest, ARolledObservationGivesARolledPose) {
  auto m = Trained("p01_cvfh");
  ASSERT_NE(m, nullptr);
  const testing::ConformanceView* mug = nullptr;
  for (const auto& v : Data().held_out) {
    if (v.model_id == "mug_00" && mug == nullptr) mug = &v;
  }
  ASSERT_NE(mug, nullptr);
  for (const double roll_deg : {60.0, 150.0, 250.0}) {
    const Eigen::Isometry3d roll(Eigen::AngleAxisd(roll_deg * kPi / 180.0, Eigen::Vector3d::UnitZ()));
    auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZRGB>>();
    for (const auto& p : *mug->labeled.sample.cloud) {
      if (!std::isfinite(p.x)) continue;
      pcl::PointXYZRGB q = p;
      q.getVector3fMap() = (roll * p.getVector3fMap().cast<double>()).cast<float>();
      cloud->push_back(q);
    }
    Sample s = mug->labeled.sample;
    s.cloud = cloud;
    const RecognitionResult r = m->Recognize(s);
    ASSERT_TRUE(r.status.ok()) << r.status.message();
    const Eigen::Isometry3d truth = roll * mug->T_cam_obj;
    const double adi = evaluators::Adi(r.hypotheses.front().T_cam_obj, truth, PointsOf(ModelOf("mug_00")));
    std::cout << "[p01 rolled mug] roll " << roll_deg << ": " << r.hypotheses.front().model_id << " ADI "
              << adi * 1000 << " mm, rotation error "
              << evaluators::RotationErrorDeg(r.hypotheses.front().T_cam_obj, truth) << " deg\n";
    // A wrong roll turns the mug's axis away from the truth (ADI of a third of the diameter at 90
    // degrees); 0.2 d as the conformance suite.
    EXPECT_EQ(r.hypotheses.front().model_id, "mug_00");
    EXPECT_LT(adi, 0.2 * ModelOf("mug_00").mesh->Diameter()) << "roll " << roll_deg;
  }
}

TEST(P01RecognizerTest, NumCandidatesBoundsTheHypotheses) {
  auto m5 = Trained("p01_cvfh", json{{"num_candidates", 5}});
  ASSERT_NE(m5, nullptr);
  const RecognitionResult r = m5->Recognize(Data().held_out.front().labeled.sample);
  ASSERT_TRUE(r.status.ok()) << r.status.message();
  EXPECT_EQ(r.hypotheses.size(), 5u);
  for (size_t i = 1; i < r.hypotheses.size(); ++i) EXPECT_LE(r.hypotheses[i].score, r.hypotheses[i - 1].score);
}

TEST(P01RecognizerTest, OurCvfhAndEsfRunThroughThePipeline) {
  for (const char* name : {"p01_our_cvfh", "p01_esf"}) {
    auto m = Trained(name);
    ASSERT_NE(m, nullptr);
    const RecognitionResult r = m->Recognize(Data().held_out.back().labeled.sample);
    ASSERT_TRUE(r.status.ok()) << name << ": " << r.status.message();
    ASSERT_FALSE(r.hypotheses.empty());
    std::cout << "[p01 " << name << "] " << Data().held_out.back().labeled.sample.id << ": best "
              << r.hypotheses.front().model_id << "\n";
  }
}

}  // namespace
}  // namespace perceptbench::p01
