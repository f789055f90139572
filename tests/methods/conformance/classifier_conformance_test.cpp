// Conformance suite of the classification family: the same checks over every registered
// ObjectClassifier (Ceres evaluator_test.cc shape). A new classifier registered in
// RegisterBuiltinMethods is picked up here without any edit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "methods/register_builtin.h"
#include "tests/methods/conformance/conformance_data.h"

namespace perceptbench {
namespace {

using nlohmann::json;

std::vector<std::string> ClassifierNames() { return testing::BuiltinRegistries().classifiers.Names(); }

/// Everything that must agree for two results to count as identical (timings excluded).
void ExpectSameResult(const ClassificationResult& a, const ClassificationResult& b, const std::string& what) {
  EXPECT_EQ(a.status.code(), b.status.code()) << what;
  EXPECT_EQ(a.status.message(), b.status.message()) << what;
  ASSERT_EQ(a.ranking.size(), b.ranking.size()) << what;
  for (size_t i = 0; i < a.ranking.size(); ++i) {
    EXPECT_EQ(a.ranking[i].label, b.ranking[i].label) << what << " rank " << i;
    EXPECT_EQ(a.ranking[i].score, b.ranking[i].score) << what << " rank " << i;
    const bool both_nan = std::isnan(a.ranking[i].distance) && std::isnan(b.ranking[i].distance);
    if (!both_nan) {
      EXPECT_EQ(a.ranking[i].distance, b.ranking[i].distance) << what << " rank " << i;
    }
    EXPECT_EQ(a.ranking[i].nearest_id, b.ranking[i].nearest_id) << what << " rank " << i;
  }
}

/// Checks that need no rendered data (params, names).
class ClassifierApiConformanceTest : public ::testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<ObjectClassifier> Make(const json& params = json::object()) const {
    Result<std::unique_ptr<ObjectClassifier>> m = testing::BuiltinRegistries().classifiers.Create(GetParam(), params);
    EXPECT_TRUE(m.ok()) << m.status().message();
    return m.ok() ? std::move(m).value() : nullptr;
  }
};

/// Checks on views rendered by the real OSMesa renderer (rendered once per process).
class ClassifierConformanceTest : public ClassifierApiConformanceTest {
 protected:
  void SetUp() override {
    const auto& data = testing::ConformanceViews();
    ASSERT_TRUE(data.ok()) << "rendering the conformance views failed: " << data.status().message();
    labels_ = data.value().labels;
    training_ = data.value().TrainingSamples();
    for (const auto& v : data.value().held_out) held_out_.push_back(v.labeled);
  }
  std::unique_ptr<ObjectClassifier> MakeTrained() const {
    auto m = Make();
    if (m == nullptr) return nullptr;
    const Status s = m->Train(training_);
    EXPECT_TRUE(s.ok()) << s.message();
    return s.ok() ? std::move(m) : nullptr;
  }
  std::vector<std::string> labels_;
  std::vector<LabeledSample> training_;  // 42 views per model
  std::vector<LabeledSample> held_out_;  // 3 views per model between training views
};

TEST_P(ClassifierApiConformanceTest, ReportsItsRegisteredName) {
  auto m = Make();
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->Name(), GetParam());
}

TEST_P(ClassifierConformanceTest, ClassifiesHeldOutViewsOfDistinctShapes) {
  auto m = MakeTrained();
  ASSERT_NE(m, nullptr);
  for (const LabeledSample& test : held_out_) {
    const ClassificationResult r = m->Classify(test.sample);
    ASSERT_TRUE(r.status.ok()) << test.sample.id << ": " << r.status.message();
    ASSERT_FALSE(r.ranking.empty()) << test.sample.id;
    EXPECT_EQ(r.TopLabel(), test.label) << test.sample.id << " (runner-up "
                                        << (r.ranking.size() > 1 ? r.ranking[1].label : "-") << ")";
    for (size_t i = 1; i < r.ranking.size(); ++i) {
      EXPECT_GE(r.ranking[i - 1].score, r.ranking[i].score) << test.sample.id << ": ranking not best first";
    }
    for (const LabelScore& s : r.ranking) {
      EXPECT_NE(std::find(labels_.begin(), labels_.end(), s.label), labels_.end())
          << "ranked label \"" << s.label << "\" was never trained";
      EXPECT_TRUE(std::isfinite(s.score)) << s.label;
    }
    EXPECT_FALSE(r.times.stages.empty()) << "no stage times recorded";
    for (const StageTime& t : r.times.stages) EXPECT_GE(t.ms, 0.0) << t.stage;
  }
}

TEST_P(ClassifierConformanceTest, IsDeterministic) {
  auto a = MakeTrained();
  auto b = MakeTrained();  // a second instance trained on the same data
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  for (const LabeledSample& test : held_out_) {
    const ClassificationResult first = a->Classify(test.sample);
    ExpectSameResult(first, a->Classify(test.sample), test.sample.id + " twice");
    ExpectSameResult(first, b->Classify(test.sample), test.sample.id + " other instance");
  }
}

TEST_P(ClassifierConformanceTest, ConcurrentClassifyMatchesSequential) {
  auto m = MakeTrained();
  ASSERT_NE(m, nullptr);
  const std::vector<LabeledSample>& tests = held_out_;
  std::vector<ClassificationResult> sequential;
  for (const auto& t : tests) sequential.push_back(m->Classify(t.sample));
  std::vector<ClassificationResult> parallel(tests.size());
  std::vector<std::thread> threads;
  for (int w = 0; w < 2; ++w) {
    threads.emplace_back([&, w] {
      for (size_t i = w; i < tests.size(); i += 2) parallel[i] = m->Classify(tests[i].sample);
    });
  }
  for (auto& t : threads) t.join();
  for (size_t i = 0; i < tests.size(); ++i) ExpectSameResult(sequential[i], parallel[i], tests[i].sample.id);
}

TEST_P(ClassifierConformanceTest, UnusableCloudsGiveAnErrorStatusNotACrash) {
  auto m = MakeTrained();
  ASSERT_NE(m, nullptr);
  for (const Sample& s : testing::UnusableSamples()) {
    const ClassificationResult r = m->Classify(s);
    EXPECT_FALSE(r.status.ok()) << s.id << " was classified as \"" << r.TopLabel() << "\"";
    EXPECT_TRUE(r.ranking.empty()) << s.id;
    EXPECT_EQ(r.TopLabel(), "") << s.id;
    EXPECT_FALSE(r.status.message().empty()) << s.id;
  }
}

TEST_P(ClassifierApiConformanceTest, ClassifyBeforeTrainFails) {
  auto m = Make();
  ASSERT_NE(m, nullptr);
  const ClassificationResult r = m->Classify(testing::SphereCapSample());
  EXPECT_FALSE(r.status.ok());
  EXPECT_TRUE(r.ranking.empty());
}

TEST_P(ClassifierConformanceTest, BadTrainingSetsAreRejectedAndKeepThePreviousTraining) {
  auto m = MakeTrained();
  ASSERT_NE(m, nullptr);
  const LabeledSample& probe = held_out_.front();
  const ClassificationResult before = m->Classify(probe.sample);
  ASSERT_TRUE(before.status.ok()) << before.status.message();

  EXPECT_FALSE(m->Train({}).ok()) << "an empty training set was accepted";

  std::vector<LabeledSample> with_bad = {training_.front()};
  LabeledSample bad;
  bad.label = training_.front().label;
  bad.sample = testing::UnusableSamples()[2];  // NaN only
  with_bad.push_back(bad);
  const Status s = m->Train(with_bad);
  EXPECT_FALSE(s.ok()) << "a NaN-only training sample was accepted";
  EXPECT_NE(s.message().find(bad.sample.id), std::string::npos) << "error does not name the sample: " << s.message();

  std::vector<LabeledSample> unlabeled = {training_.front()};
  unlabeled.front().label.clear();
  EXPECT_FALSE(m->Train(unlabeled).ok()) << "an empty label was accepted";

  ExpectSameResult(before, m->Classify(probe.sample), "after rejected Train calls");
}

TEST_P(ClassifierApiConformanceTest, ParamsSurviveAJsonRoundTrip) {
  auto m = Make();
  ASSERT_NE(m, nullptr);
  const json params = m->ParamsJson();
  ASSERT_TRUE(params.is_object()) << params.dump();
  Result<std::unique_ptr<ObjectClassifier>> again =
      testing::BuiltinRegistries().classifiers.Create(GetParam(), json::parse(params.dump()));
  ASSERT_TRUE(again.ok()) << again.status().message();
  EXPECT_EQ(again.value()->ParamsJson(), params);
}

TEST_P(ClassifierApiConformanceTest, InvalidParamsAreRejectedNamingTheField) {
  const auto& registry = testing::BuiltinRegistries().classifiers;
  {
    Result<std::unique_ptr<ObjectClassifier>> r = registry.Create(GetParam(), json{{"no_such_param_xyz", 1}});
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.status().code(), StatusCode::kInvalidInput);
    EXPECT_NE(r.status().message().find("no_such_param_xyz"), std::string::npos) << r.status().message();
  }
  EXPECT_FALSE(registry.Create(GetParam(), json::array({1, 2})).ok()) << "params that are not an object";
  auto m = Make();
  ASSERT_NE(m, nullptr);
  const json defaults = m->ParamsJson();
  for (auto it = defaults.begin(); it != defaults.end(); ++it) {
    json wrong = defaults;
    wrong[it.key()] = it.value().is_string() ? json(12345) : json("wrong_type");
    Result<std::unique_ptr<ObjectClassifier>> r = registry.Create(GetParam(), wrong);
    ASSERT_FALSE(r.ok()) << it.key() << " accepted " << wrong[it.key()].dump();
    EXPECT_EQ(r.status().code(), StatusCode::kInvalidInput) << it.key();
    EXPECT_NE(r.status().message().find(it.key()), std::string::npos)
        << "error does not name " << it.key() << ": " << r.status().message();
  }
}

TEST_P(ClassifierApiConformanceTest, UnknownMethodNamesListTheValidOnes) {
  Result<std::unique_ptr<ObjectClassifier>> r = testing::BuiltinRegistries().classifiers.Create(GetParam() + "_typo", json());
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidInput);
  for (const std::string& name : ClassifierNames()) {
    EXPECT_NE(r.status().message().find(name), std::string::npos) << r.status().message();
  }
}

std::string ParamName(const ::testing::TestParamInfo<std::string>& info) { return info.param; }
INSTANTIATE_TEST_SUITE_P(AllClassifiers, ClassifierApiConformanceTest, ::testing::ValuesIn(ClassifierNames()), ParamName);
INSTANTIATE_TEST_SUITE_P(AllClassifiers, ClassifierConformanceTest, ::testing::ValuesIn(ClassifierNames()), ParamName);

}  // namespace
}  // namespace perceptbench
