#include "experiments/runner/thread_budget.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <tbb/global_control.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "experiments/families/kit/trained_classifiers.h"

namespace perceptbench::experiments {
namespace {

TEST(ThreadBudgetTest, ExtrasAreGrantedOnlyUpToTheCeilingAndTbbRunsOnTheCaller) {
  {
    const ThreadBudget::Scope budget(3);
    EXPECT_EQ(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism), 1u);
    const ThreadBudget::Worker worker;
    EXPECT_EQ(ThreadBudget::AcquireExtra(5), 2);  // 3 - the worker
    EXPECT_EQ(ThreadBudget::AcquireExtra(1), 0);
    ThreadBudget::Release(2);
    {
      const ThreadBudget::Lend lend;  // the worker waits for someone else: its thread is free
      EXPECT_EQ(ThreadBudget::AcquireExtra(5), 3);
      ThreadBudget::Release(3);
    }
    EXPECT_EQ(ThreadBudget::InUse(), 1);
    EXPECT_EQ(ThreadBudget::PeakInUse(), 3);
  }
  EXPECT_EQ(ThreadBudget::AcquireExtra(4), 4);  // no budget installed: unlimited
  ThreadBudget::Release(4);
}

TEST(ThreadBudgetTest, ForEachRunsEveryIndexOnceOnNoMoreThreadsThanGranted) {
  const ThreadBudget::Scope budget(2);
  const ThreadBudget::Worker worker;
  std::vector<std::atomic<int>> calls(7);
  std::atomic<int> running{0}, peak{0};
  ThreadBudget::ForEach(calls.size(), /*max_threads=*/4, [&](size_t k) {
    const int now = ++running;
    for (int seen = peak; now > seen && !peak.compare_exchange_weak(seen, now);) {
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    ++calls[k];
    --running;
  });
  for (const auto& c : calls) EXPECT_EQ(c.load(), 1);
  EXPECT_EQ(peak.load(), 2);  // the caller and the one extra thread the budget of 2 has
  EXPECT_EQ(ThreadBudget::InUse(), 1);  // the extra thread is given back
  ThreadBudget::ForEach(0, 4, [&](size_t) { ADD_FAILURE() << "no index to run"; });
}

// Trains for a while, recording how many trainings run at once.
class SlowClassifier final : public ObjectClassifier {
 public:
  SlowClassifier(std::atomic<int>* running, std::atomic<int>* peak) : running_(running), peak_(peak) {}
  std::string Name() const override { return "slow"; }
  nlohmann::json ParamsJson() const override { return nlohmann::json::object(); }
  Status Train(const std::vector<LabeledSample>&) override {
    const int now = ++*running_;
    for (int seen = *peak_; now > seen && !peak_->compare_exchange_weak(seen, now);) {
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
    --*running_;
    return Status::Ok();
  }
  ClassificationResult Classify(const Sample&) const override { return {}; }

 private:
  std::atomic<int>* running_;
  std::atomic<int>* peak_;
};

int PeakConcurrentTrainings(int budget_threads, int training_threads) {
  std::atomic<int> running{0}, peak{0};
  const ThreadBudget::Scope budget(budget_threads);
  TrainedClassifierSets sets({"a", "b", "c", "d"}, [&](size_t) -> Result<std::unique_ptr<ObjectClassifier>> {
    return std::unique_ptr<ObjectClassifier>(new SlowClassifier(&running, &peak));
  }, training_threads);
  const ThreadBudget::Worker worker;
  EXPECT_TRUE(sets.Get("k", [] { return Result<std::vector<LabeledSample>>(std::vector<LabeledSample>{}); }).ok());
  EXPECT_LE(ThreadBudget::PeakInUse(), budget_threads);
  return peak;
}

TEST(ThreadBudgetTest, TrainingThreadsNeverExceedTheRunsThreads) {
  EXPECT_EQ(PeakConcurrentTrainings(/*budget_threads=*/1, /*training_threads=*/4), 1);
  EXPECT_EQ(PeakConcurrentTrainings(/*budget_threads=*/2, /*training_threads=*/4), 2);
  EXPECT_EQ(PeakConcurrentTrainings(/*budget_threads=*/8, /*training_threads=*/4), 4);
}

TEST(ThreadBudgetTest, AWorkerWaitingForAnothersTrainingLendsItsThread) {
  std::atomic<int> running{0}, peak{0};
  const ThreadBudget::Scope budget(2);
  TrainedClassifierSets sets({"a", "b"}, [&](size_t) -> Result<std::unique_ptr<ObjectClassifier>> {
    return std::unique_ptr<ObjectClassifier>(new SlowClassifier(&running, &peak));
  }, /*training_threads=*/2);
  auto training = [] { return Result<std::vector<LabeledSample>>(std::vector<LabeledSample>{}); };
  std::atomic<bool> first_in{false};
  std::thread trainer([&] {
    const ThreadBudget::Worker worker;
    first_in = true;
    EXPECT_TRUE(sets.Get("k", training).ok());
  });
  std::thread waiter([&] {
    const ThreadBudget::Worker worker;
    EXPECT_TRUE(sets.Get("k", training).ok());
  });
  trainer.join();
  waiter.join();
  EXPECT_TRUE(first_in);
  EXPECT_LE(ThreadBudget::PeakInUse(), 2);
  EXPECT_EQ(ThreadBudget::InUse(), 0);
}

}  // namespace
}  // namespace perceptbench::experiments
