// Conformance suite of the recognition (6-DOF pose) family: the same checks over every registered
// PoseEstimator. A new estimator registered in RegisterBuiltinMethods is picked up without any edit.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "experiments/evaluators/pose_metrics.h"
#include "methods/register_builtin.h"
#include "tests/methods/conformance/conformance_data.h"

namespace perceptbench {
namespace {

using nlohmann::json;

std::vector<std::string> EstimatorNames() { return testing::BuiltinRegistries().pose_estimators.Names(); }

/// A coarse but sane pose: ADI (ADD-S, symmetry-aware; Hinterstoisser et al., ACCV 2012) below 20% of
/// the model diameter. Twice the usual 10% "correct pose" criterion on purpose: the held-out views lie
/// about 20 degrees from the nearest training view and the suite must admit view-based methods without
/// refinement (pcl_vfh_nn_pose reaches 0.16 d on torus_00/test_0 and 0.11 d on the mug). Accuracy
/// proper is measured by the experiments (p01: MSSD <= 0.1 d).
constexpr double kAdiFractionOfDiameter = 0.2;

void ExpectSamePoseResult(const RecognitionResult& a, const RecognitionResult& b, const std::string& what) {
  EXPECT_EQ(a.status.code(), b.status.code()) << what;
  EXPECT_EQ(a.status.message(), b.status.message()) << what;
  ASSERT_EQ(a.hypotheses.size(), b.hypotheses.size()) << what;
  for (size_t i = 0; i < a.hypotheses.size(); ++i) {
    const Hypothesis& x = a.hypotheses[i];
    const Hypothesis& y = b.hypotheses[i];
    EXPECT_EQ(x.model_id, y.model_id) << what << " #" << i;
    EXPECT_EQ(x.T_cam_obj.matrix(), y.T_cam_obj.matrix()) << what << " #" << i;
    EXPECT_EQ(x.score, y.score) << what << " #" << i;
    EXPECT_EQ(x.segment, y.segment) << what << " #" << i;
    EXPECT_EQ(x.attributes, y.attributes) << what << " #" << i;
  }
}

/// Up to ~1000 mesh vertices (every k-th), model frame, metres.
evaluators::ModelPoints ModelPointsOf(const CadModel& model) {
  evaluators::ModelPoints points;
  const auto& v = model.mesh->vertices;
  const size_t step = std::max<size_t>(1, v.size() / 1000);
  for (size_t i = 0; i < v.size(); i += step) points.push_back(v[i].cast<double>());
  return points;
}

class PoseEstimatorApiConformanceTest : public ::testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<PoseEstimator> Make(const json& params = json::object()) const {
    Result<std::unique_ptr<PoseEstimator>> m = testing::BuiltinRegistries().pose_estimators.Create(GetParam(), params);
    EXPECT_TRUE(m.ok()) << m.status().message();
    return m.ok() ? std::move(m).value() : nullptr;
  }
};

class PoseEstimatorConformanceTest : public PoseEstimatorApiConformanceTest {
 protected:
  void SetUp() override {
    const auto& data = testing::ConformanceViews();
    ASSERT_TRUE(data.ok()) << "rendering the conformance views failed: " << data.status().message();
    data_ = &data.value();
  }
  std::unique_ptr<PoseEstimator> MakeTrained() const {
    auto m = Make();
    if (m == nullptr) return nullptr;
    const Status s = m->Train(data_->PoseTraining());
    EXPECT_TRUE(s.ok()) << s.message();
    return s.ok() ? std::move(m) : nullptr;
  }
  const CadModel& Model(const std::string& id) const {
    for (const CadModel& m : data_->models) {
      if (m.id == id) return m;
    }
    ADD_FAILURE() << "no model " << id;
    return data_->models.front();
  }
  const testing::ConformanceData* data_ = nullptr;
};

TEST_P(PoseEstimatorApiConformanceTest, ReportsItsRegisteredName) {
  auto m = Make();
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->Name(), GetParam());
}

TEST_P(PoseEstimatorConformanceTest, RecognisesHeldOutViewsWithACorrectPose) {
  auto m = MakeTrained();
  ASSERT_NE(m, nullptr);
  for (const testing::ConformanceView& test : data_->held_out) {
    const std::string& id = test.labeled.sample.id;
    const RecognitionResult r = m->Recognize(test.labeled.sample);
    ASSERT_TRUE(r.status.ok()) << id << ": " << r.status.message();
    ASSERT_FALSE(r.hypotheses.empty()) << id;
    const Hypothesis& best = r.hypotheses.front();
    EXPECT_EQ(best.model_id, test.model_id) << id;
    const CadModel& model = Model(test.model_id);
    const double adi = evaluators::Adi(best.T_cam_obj, test.T_cam_obj, ModelPointsOf(model));
    const double diameter = model.mesh->Diameter();
    EXPECT_LT(adi, kAdiFractionOfDiameter * diameter)
        << id << ": ADI " << adi * 1000 << " mm, diameter " << diameter * 1000 << " mm, rotation error "
        << evaluators::RotationErrorDeg(best.T_cam_obj, test.T_cam_obj) << " deg (symmetries ignored), translation "
        << evaluators::TranslationError(best.T_cam_obj, test.T_cam_obj) * 1000 << " mm";
    for (size_t i = 0; i < r.hypotheses.size(); ++i) {
      const Hypothesis& h = r.hypotheses[i];
      EXPECT_TRUE(h.T_cam_obj.matrix().allFinite()) << id << " #" << i;
      const Eigen::Matrix3d R = h.T_cam_obj.linear();
      EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-6) << id << " #" << i << ": not a rotation";
      EXPECT_GT(R.determinant(), 0.0) << id << " #" << i;
      EXPECT_TRUE(std::isfinite(h.score)) << id << " #" << i;
      if (i > 0 && h.segment == r.hypotheses[i - 1].segment) {
        EXPECT_LE(h.score, r.hypotheses[i - 1].score) << id << ": not best first within segment " << h.segment;
      }
      if (i > 0) {
        EXPECT_GE(h.segment, r.hypotheses[i - 1].segment) << id << ": segments not ascending";
      }
    }
    EXPECT_FALSE(r.times.stages.empty()) << "no stage times recorded";
  }
}

TEST_P(PoseEstimatorConformanceTest, IsDeterministic) {
  auto a = MakeTrained();
  auto b = MakeTrained();
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  for (const testing::ConformanceView& test : data_->held_out) {
    const RecognitionResult first = a->Recognize(test.labeled.sample);
    ExpectSamePoseResult(first, a->Recognize(test.labeled.sample), test.labeled.sample.id + " twice");
    ExpectSamePoseResult(first, b->Recognize(test.labeled.sample), test.labeled.sample.id + " other instance");
  }
}

TEST_P(PoseEstimatorConformanceTest, ConcurrentRecognizeMatchesSequential) {
  auto m = MakeTrained();
  ASSERT_NE(m, nullptr);
  const auto& tests = data_->held_out;
  std::vector<RecognitionResult> sequential;
  for (const auto& t : tests) sequential.push_back(m->Recognize(t.labeled.sample));
  std::vector<RecognitionResult> parallel(tests.size());
  std::vector<std::thread> threads;
  for (int w = 0; w < 2; ++w) {
    threads.emplace_back([&, w] {
      for (size_t i = w; i < tests.size(); i += 2) parallel[i] = m->Recognize(tests[i].labeled.sample);
    });
  }
  for (auto& t : threads) t.join();
  for (size_t i = 0; i < tests.size(); ++i) ExpectSamePoseResult(sequential[i], parallel[i], tests[i].labeled.sample.id);
}

TEST_P(PoseEstimatorConformanceTest, UnusableCloudsGiveAnErrorStatusNotACrash) {
  auto m = MakeTrained();
  ASSERT_NE(m, nullptr);
  for (const Sample& s : testing::UnusableSamples()) {
    const RecognitionResult r = m->Recognize(s);
    EXPECT_FALSE(r.status.ok()) << s.id << " gave " << r.hypotheses.size() << " hypotheses";
    EXPECT_TRUE(r.hypotheses.empty()) << s.id;
    EXPECT_FALSE(r.status.message().empty()) << s.id;
  }
}

TEST_P(PoseEstimatorApiConformanceTest, RecognizeBeforeTrainFails) {
  auto m = Make();
  ASSERT_NE(m, nullptr);
  const RecognitionResult r = m->Recognize(testing::SphereCapSample());
  EXPECT_FALSE(r.status.ok());
  EXPECT_TRUE(r.hypotheses.empty());
}

TEST_P(PoseEstimatorConformanceTest, BadTrainingSetsAreRejectedAndKeepThePreviousTraining) {
  auto m = MakeTrained();
  ASSERT_NE(m, nullptr);
  const Sample& probe = data_->held_out.front().labeled.sample;
  const RecognitionResult before = m->Recognize(probe);
  ASSERT_TRUE(before.status.ok()) << before.status.message();

  EXPECT_FALSE(m->Train(PoseTrainingSet{}).ok()) << "an empty training set was accepted";
  PoseTrainingSet unknown_model = data_->PoseTraining();
  unknown_model.views.back().model_id = "no_such_model_17";
  const Status s = m->Train(unknown_model);
  EXPECT_FALSE(s.ok()) << "a view of an unknown model was accepted";
  EXPECT_NE(s.message().find("no_such_model_17"), std::string::npos) << s.message();
  PoseTrainingSet duplicate = data_->PoseTraining();
  duplicate.models.push_back(duplicate.models.front());
  EXPECT_FALSE(m->Train(duplicate).ok()) << "duplicate model ids were accepted";

  ExpectSamePoseResult(before, m->Recognize(probe), "after rejected Train calls");
}

TEST_P(PoseEstimatorApiConformanceTest, ParamsSurviveAJsonRoundTrip) {
  auto m = Make();
  ASSERT_NE(m, nullptr);
  const json params = m->ParamsJson();
  ASSERT_TRUE(params.is_object()) << params.dump();
  Result<std::unique_ptr<PoseEstimator>> again =
      testing::BuiltinRegistries().pose_estimators.Create(GetParam(), json::parse(params.dump()));
  ASSERT_TRUE(again.ok()) << again.status().message();
  EXPECT_EQ(again.value()->ParamsJson(), params);
}

TEST_P(PoseEstimatorApiConformanceTest, InvalidParamsAreRejectedNamingTheField) {
  const auto& registry = testing::BuiltinRegistries().pose_estimators;
  Result<std::unique_ptr<PoseEstimator>> r = registry.Create(GetParam(), json{{"no_such_param_xyz", 1}});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("no_such_param_xyz"), std::string::npos) << r.status().message();
  EXPECT_FALSE(registry.Create(GetParam(), json("not an object")).ok());
  auto m = Make();
  ASSERT_NE(m, nullptr);
  const json defaults = m->ParamsJson();
  for (auto it = defaults.begin(); it != defaults.end(); ++it) {
    json wrong = defaults;
    wrong[it.key()] = it.value().is_string() ? json(12345) : json("wrong_type");
    Result<std::unique_ptr<PoseEstimator>> bad = registry.Create(GetParam(), wrong);
    ASSERT_FALSE(bad.ok()) << it.key() << " accepted " << wrong[it.key()].dump();
    EXPECT_EQ(bad.status().code(), StatusCode::kInvalidInput) << it.key();
    EXPECT_NE(bad.status().message().find(it.key()), std::string::npos) << bad.status().message();
  }
}

TEST_P(PoseEstimatorApiConformanceTest, UnknownMethodNamesListTheValidOnes) {
  Result<std::unique_ptr<PoseEstimator>> r = testing::BuiltinRegistries().pose_estimators.Create(GetParam() + "_typo", json());
  ASSERT_FALSE(r.ok());
  for (const std::string& name : EstimatorNames()) {
    EXPECT_NE(r.status().message().find(name), std::string::npos) << r.status().message();
  }
}

std::string PoseParamName(const ::testing::TestParamInfo<std::string>& info) { return info.param; }
INSTANTIATE_TEST_SUITE_P(AllPoseEstimators, PoseEstimatorApiConformanceTest, ::testing::ValuesIn(EstimatorNames()),
                         PoseParamName);
INSTANTIATE_TEST_SUITE_P(AllPoseEstimators, PoseEstimatorConformanceTest, ::testing::ValuesIn(EstimatorNames()),
                         PoseParamName);

}  // namespace
}  // namespace perceptbench
