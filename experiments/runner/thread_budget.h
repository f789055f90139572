// The ceiling on the threads of a run (`--threads N`, issue 18 case 17): the runner's trial workers
// and every helper pool inside them (several methods training at once, descriptor prefetching)
// together never run more than N threads, and TBB loops inside trials (ray casting, ground truth)
// add none. A helper pool asks for extra threads and works with what it is granted; a trial worker
// that blocks waiting for another's work (a shared training) lends its thread meanwhile. Results do
// not depend on the grant: pools only change how fast the same work is done.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>

namespace perceptbench::experiments {

class ThreadBudget {
 public:
  /// Installs a budget of `threads` (>= 1) for the scope of the returned object (one run) and limits
  /// TBB to the calling thread (tbb::global_control). Without one, the budget is unlimited.
  class Scope {
   public:
    explicit Scope(int threads);
    ~Scope();
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    struct Tbb;
    std::unique_ptr<Tbb> tbb_;
  };

  /// Held by each trial worker for its lifetime: one thread of the budget.
  class Worker {
   public:
    Worker();
    ~Worker();
    Worker(const Worker&) = delete;
    Worker& operator=(const Worker&) = delete;
  };

  /// Held while the calling worker blocks on another thread's work: its thread is lent to the budget
  /// and taken back (waiting for it if need be) at the end of the scope.
  class Lend {
   public:
    Lend();
    ~Lend();
    Lend(const Lend&) = delete;
    Lend& operator=(const Lend&) = delete;
  };

  /// Up to `wanted` extra threads now (0 when the budget is used up); give them back with Release.
  /// Unlimited budget: `wanted`.
  static int AcquireExtra(int wanted);
  static void Release(int threads);
  /// Runs work(k) once for every k in [0, count): on the calling thread and on up to max_threads - 1
  /// extra threads granted now by AcquireExtra (released when all are done). Which thread runs which
  /// k is not fixed, so work(k) must not depend on it. Returns when every call has returned.
  static void ForEach(size_t count, int max_threads, const std::function<void(size_t k)>& work);
  /// Threads in use (workers + extras) and the most ever in use under the current Scope (tests).
  static int InUse();
  static int PeakInUse();
};

}  // namespace perceptbench::experiments
