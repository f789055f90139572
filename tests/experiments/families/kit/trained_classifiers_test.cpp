#include "experiments/families/kit/trained_classifiers.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <map>
#include <string>
#include <thread>
#include <vector>

namespace perceptbench::experiments {
namespace {

// Predicts the label it saw most often in training, ranking the others after it in name order; fails
// training when a sample is labelled `fail_on`.
class MajorityClassifier final : public ObjectClassifier {
 public:
  MajorityClassifier(std::string fail_on, std::atomic<int>* trainings) : fail_on_(std::move(fail_on)), trainings_(trainings) {}
  std::string Name() const override { return "majority"; }
  nlohmann::json ParamsJson() const override { return nlohmann::json::object(); }
  Status Train(const std::vector<LabeledSample>& training) override {
    ++*trainings_;
    std::map<std::string, int> counts;
    for (const auto& s : training) {
      if (s.label == fail_on_) return InvalidInput("sample " + s.sample.id + " has the refused label");
      ++counts[s.label];
    }
    ranking_.clear();
    for (const auto& [label, n] : counts) ranking_.push_back(LabelScore{label, static_cast<double>(n), 0.0, ""});
    std::stable_sort(ranking_.begin(), ranking_.end(), [](const LabelScore& a, const LabelScore& b) { return a.score > b.score; });
    return Status::Ok();
  }
  ClassificationResult Classify(const Sample&) const override {
    ClassificationResult r;
    r.ranking = ranking_;
    if (ranking_.empty()) r.status = InvalidInput("not trained");
    return r;
  }

 private:
  std::string fail_on_;
  std::atomic<int>* trainings_;
  std::vector<LabelScore> ranking_;
};

std::vector<LabeledSample> Samples(const std::vector<std::string>& labels) {
  std::vector<LabeledSample> out;
  for (size_t i = 0; i < labels.size(); ++i) out.push_back({Sample{}, labels[i]});
  for (size_t i = 0; i < labels.size(); ++i) out[i].sample.id = "s" + std::to_string(i);
  return out;
}

TEST(TrainedClassifierSetsTest, TrainsEachKeyOnceAcrossThreadsAndClassifiesWithTheTrainedSet) {
  std::atomic<int> trainings{0}, trainings_of_samples{0};
  TrainedClassifierSets sets({"a", "b"}, [&](size_t) -> Result<std::unique_ptr<ObjectClassifier>> {
    return std::unique_ptr<ObjectClassifier>(new MajorityClassifier("", &trainings));
  }, /*training_threads=*/2);
  auto training = [&]() -> Result<std::vector<LabeledSample>> {
    ++trainings_of_samples;
    return Samples({"cup", "cup", "box"});
  };
  std::vector<std::thread> workers;
  std::atomic<int> ok{0};
  for (int t = 0; t < 4; ++t) {
    workers.emplace_back([&] { ok += sets.Get("fold0", training).ok(); });
  }
  for (auto& w : workers) w.join();
  EXPECT_EQ(ok, 4);
  EXPECT_EQ(trainings_of_samples, 1);
  EXPECT_EQ(trainings, 2);  // one per method

  auto set = sets.Get("fold0", training);
  ASSERT_TRUE(set.ok());
  ASSERT_EQ((*set)->size(), 2u);
  const TimedClassification c = ClassifyTimed(*(**set)[0], Sample{});
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(c.result.TopLabel(), "cup");
  EXPECT_TRUE(c.Correct("cup"));
  EXPECT_FALSE(c.Correct("box"));
  EXPECT_EQ(c.TruthRank("box"), 2);
  EXPECT_EQ(c.TruthRank("can"), -1);
  EXPECT_GE(c.classify_ms, 0.0);

  ASSERT_TRUE(sets.Get("fold1", training).ok());  // another key trains again
  EXPECT_EQ(trainings_of_samples, 2);
  sets.Release("fold0");
  ASSERT_TRUE(sets.Get("fold0", training).ok());  // released: trained anew
  EXPECT_EQ(trainings_of_samples, 3);
}

TEST(TrainedClassifierSetsTest, KeepsTheFirstFailureInMethodOrderForEveryCallerOfTheKey) {
  std::atomic<int> trainings{0};
  TrainedClassifierSets sets({"first", "second", "third"}, [&](size_t m) -> Result<std::unique_ptr<ObjectClassifier>> {
    return std::unique_ptr<ObjectClassifier>(new MajorityClassifier(m == 0 ? "" : "box", &trainings));
  });
  auto training = [] () -> Result<std::vector<LabeledSample>> { return Samples({"cup", "box"}); };
  auto set = sets.Get("k", training, " (fold 3)");
  ASSERT_FALSE(set.ok());
  EXPECT_EQ(set.status().message().rfind("training second (fold 3): sample s1", 0), 0u) << set.status().message();
  const int after_first = trainings;
  auto again = sets.Get("k", training, " (fold 3)");
  ASSERT_FALSE(again.ok());
  EXPECT_EQ(again.status().message(), set.status().message());
  EXPECT_EQ(trainings, after_first);  // not retrained

  auto no_samples = sets.Get("empty", []() -> Result<std::vector<LabeledSample>> { return NotFound("no training views"); });
  ASSERT_FALSE(no_samples.ok());
  EXPECT_EQ(no_samples.status().message(), "no training views");
}

// A stop request gives the training up between methods (and before the samples are made), returns
// Stopped() and keeps nothing for the key: without the request, the next Get trains it to the end.
TEST(TrainedClassifierSetsTest, AStopRequestGivesTheTrainingUpAndKeepsNothingForTheKey) {
  std::atomic<bool> flag{false};
  const StopToken stop(&flag);
  std::atomic<int> trainings{0}, samples_made{0};
  TrainedClassifierSets sets({"first", "second", "third"}, [&](size_t) -> Result<std::unique_ptr<ObjectClassifier>> {
    return std::unique_ptr<ObjectClassifier>(new MajorityClassifier("", &trainings));
  });
  // The training samples set the stop flag as they are made, as a signal arriving mid-training would.
  auto training = [&]() -> Result<std::vector<LabeledSample>> {
    ++samples_made;
    flag = true;
    return Samples({"cup", "box"});
  };
  auto stopped = sets.Get("k", training, " (fold 1)", stop);
  ASSERT_FALSE(stopped.ok());
  EXPECT_EQ(stopped.status().code(), StatusCode::kUnavailable);
  EXPECT_EQ(stopped.status().message(), "training (fold 1): stopped (the run was asked to stop)");
  EXPECT_EQ(trainings, 0) << "a method trained after the stop request";

  auto before = sets.Get("k", training, " (fold 1)", stop);  // flag still set: not even the samples
  ASSERT_FALSE(before.ok());
  EXPECT_EQ(before.status().message(), "training (fold 1): stopped (the run was asked to stop)");
  EXPECT_EQ(samples_made, 1);

  auto trained = sets.Get("k", [] () -> Result<std::vector<LabeledSample>> { return Samples({"cup", "cup"}); });
  ASSERT_TRUE(trained.ok()) << trained.status().message();
  EXPECT_EQ(trainings, 3);
  EXPECT_EQ(ClassifyTimed(*(**trained)[2], Sample{}).result.TopLabel(), "cup");
}

TEST(TrainedClassifierSetsTest, AMethodThatCannotBeCreatedFailsTheKey) {
  TrainedClassifierSets sets({"m"}, [](size_t) -> Result<std::unique_ptr<ObjectClassifier>> {
    return InvalidInput("unknown method 'm'");
  });
  auto set = sets.Get("k", [] () -> Result<std::vector<LabeledSample>> { return Samples({"cup"}); });
  ASSERT_FALSE(set.ok());
  EXPECT_EQ(set.status().message(), "unknown method 'm'");
}

// A family's entry type with a column of its own, as p15's MethodEntry.
struct LabelledSpec : MethodSpec {
  std::string column;
};

TEST(MethodsFromSpecsTest, CreatesEachSpecFromTheRegistryAndPassesItToTheDecorator) {
  std::atomic<int> trainings{0};
  MethodRegistry<ObjectClassifier> registry("classification");
  registry.Add("majority", "test classifier", [&](const nlohmann::json&) -> Result<std::unique_ptr<ObjectClassifier>> {
    return std::unique_ptr<ObjectClassifier>(new MajorityClassifier("", &trainings));
  });
  std::vector<LabelledSpec> specs(2);
  specs[0].name = specs[1].name = "majority";
  specs[0].label = "first";
  specs[1].label = "second";
  std::vector<const ObjectClassifier*> decorated;
  TrainedClassifierSets sets({"first", "second"}, MethodsFromSpecs(registry, specs, [&](ObjectClassifier* m) {
                               decorated.push_back(m);
                             }));
  auto set = sets.Get("k", [] () -> Result<std::vector<LabeledSample>> { return Samples({"cup"}); });
  ASSERT_TRUE(set.ok());
  ASSERT_EQ(decorated.size(), 2u);
  EXPECT_EQ(decorated[0], (**set)[0].get());
  EXPECT_EQ(decorated[1], (**set)[1].get());

  specs[1].name = "unknown";
  auto made = MethodsFromSpecs(registry, specs)(1);
  ASSERT_FALSE(made.ok());
  EXPECT_NE(made.status().message().find("unknown"), std::string::npos);
}

}  // namespace
}  // namespace perceptbench::experiments
