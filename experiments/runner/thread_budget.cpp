#include "experiments/runner/thread_budget.h"

#include <opencv2/core/utility.hpp>
#include <tbb/global_control.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

namespace perceptbench::experiments {
namespace {

struct Budget {
  std::mutex mutex;
  std::condition_variable freed;
  int limit = 0;  // 0 = unlimited (no Scope)
  int in_use = 0;
  int peak = 0;
};

Budget& TheBudget() {
  static Budget budget;
  return budget;
}

// Takes `n` threads, waiting until they are free when `wait`; returns how many were taken.
int Take(int n, bool wait) {
  Budget& b = TheBudget();
  std::unique_lock<std::mutex> lock(b.mutex);
  if (b.limit > 0) {
    if (wait) {
      b.freed.wait(lock, [&] { return b.in_use + n <= b.limit; });
    } else {
      n = std::max(0, std::min(n, b.limit - b.in_use));
    }
  }
  b.in_use += n;
  b.peak = std::max(b.peak, b.in_use);
  return n;
}

void Give(int n) {
  Budget& b = TheBudget();
  {
    std::lock_guard<std::mutex> lock(b.mutex);
    b.in_use -= n;
  }
  b.freed.notify_all();
}

}  // namespace

// TBB loops (ray casting, ground truth) and OpenCV's parallel_for_ run on the calling thread while
// a budget is installed; OpenCV's own setting comes back afterwards.
struct ThreadBudget::Scope::Tbb {
  tbb::global_control limit{tbb::global_control::max_allowed_parallelism, 1};
  int opencv_threads = cv::getNumThreads();
  Tbb() { cv::setNumThreads(1); }
  ~Tbb() { cv::setNumThreads(opencv_threads); }
};

ThreadBudget::Scope::Scope(int threads) : tbb_(std::make_unique<Tbb>()) {
  Budget& b = TheBudget();
  std::lock_guard<std::mutex> lock(b.mutex);
  b.limit = std::max(1, threads);
  b.in_use = 0;
  b.peak = 0;
}

ThreadBudget::Scope::~Scope() {
  Budget& b = TheBudget();
  std::lock_guard<std::mutex> lock(b.mutex);
  b.limit = 0;
}

ThreadBudget::Worker::Worker() { Take(1, /*wait=*/true); }
ThreadBudget::Worker::~Worker() { Give(1); }

ThreadBudget::Lend::Lend() { Give(1); }
ThreadBudget::Lend::~Lend() { Take(1, /*wait=*/true); }

int ThreadBudget::AcquireExtra(int wanted) { return Take(std::max(0, wanted), /*wait=*/false); }
void ThreadBudget::Release(int threads) { Give(threads); }

void ThreadBudget::ForEach(size_t count, int max_threads, const std::function<void(size_t k)>& work) {
  std::atomic<size_t> next{0};
  auto loop = [&]() {
    for (size_t k = next++; k < count; k = next++) work(k);
  };
  const int wanted = static_cast<int>(std::min<size_t>(static_cast<size_t>(std::max(1, max_threads)), count)) - 1;
  const int extra = AcquireExtra(wanted);
  std::vector<std::thread> pool;
  for (int t = 0; t < extra; ++t) pool.emplace_back(loop);
  loop();
  for (auto& t : pool) t.join();
  Release(extra);
}

int ThreadBudget::InUse() {
  Budget& b = TheBudget();
  std::lock_guard<std::mutex> lock(b.mutex);
  return b.in_use;
}

int ThreadBudget::PeakInUse() {
  Budget& b = TheBudget();
  std::lock_guard<std::mutex> lock(b.mutex);
  return b.peak;
}

}  // namespace perceptbench::experiments
