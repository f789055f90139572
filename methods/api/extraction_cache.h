// One generic per-run cache of extracted values (descriptors, SIFT sets, p15's voxelised views)
// around the extractor interface of methods/api/descriptor.h, and the way a method is handed it.
//
// Key: the sample's stable id + the extractor's Name() + SHA-256 of its ParamsKey(). Values are
// deterministic functions of their key (the Extractor contract), so a cached value equals the one the
// extractor computes, results do not depend on the thread count or on which method asked first, and
// an evicted value recomputed later is the same value.
//
// Memory policy (bounded): the cache keeps at most Options::max_bytes of values, as measured by
// ApproxBytes(value) (an overload found next to each value type). When a new value takes it over the
// bound, the least recently used values (hits and insertions count as use) are dropped until it is
// under again; a value larger than the bound on its own is returned but not kept. Values a caller
// still holds stay alive through their shared_ptr (the bound is on what the cache keeps, not on what
// callers keep). Failures (a non-ok status) are kept like values, at the size of their message.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <typeinfo>
#include <unordered_map>
#include <utility>

#include "datasets/core/check.h"
#include "datasets/core/status.h"
#include "methods/api/descriptor.h"

namespace perceptbench {

/// Counters of one ExtractionCache (a snapshot).
struct ExtractionCacheStats {
  size_t hits = 0;       // lookups answered from the cache
  size_t misses = 0;     // lookups that ran the extractor
  size_t evictions = 0;  // values dropped by the memory bound
  size_t entries = 0;    // values kept now
  size_t bytes = 0;      // their ApproxBytes sum
};

/// Thread-safe: every member may be called concurrently. Two concurrent lookups of one key run the
/// extractor once (the second waits for the first). Precondition (checked): within one cache a sample
/// id names one cloud (compared by point count).
class ExtractionCache {
 public:
  struct Options {
    /// Bound on the bytes of kept values (see the top of this file). 4 GiB (a choice: a run's
    /// descriptors and views typically fit; callers with more set their own).
    size_t max_bytes = size_t{4} << 30;
  };

  ExtractionCache() : ExtractionCache(Options{}) {}
  explicit ExtractionCache(Options options) : options_(options) {}
  ExtractionCache(const ExtractionCache&) = delete;
  ExtractionCache& operator=(const ExtractionCache&) = delete;

  /// extractor.Extract(sample, times), computed on the first lookup of its key and kept (failures
  /// too). `times` receives the extractor's stages on a miss and nothing on a hit.
  template <class T>
  Result<std::shared_ptr<const T>> Get(const Extractor<T>& extractor, const Sample& sample, StageTimes* times) {
    return Get(KeyPrefix(extractor), extractor, sample, times);
  }
  /// The same with KeyPrefix(extractor) computed by the caller (CachingExtractor computes it once).
  template <class T>
  Result<std::shared_ptr<const T>> Get(const std::string& key_prefix, const Extractor<T>& extractor,
                                       const Sample& sample, StageTimes* times);

  /// "<Name()>\n<SHA-256 hex of ParamsKey()>\n": the part of a key that names the extractor.
  template <class T>
  static std::string KeyPrefix(const Extractor<T>& extractor) {
    return KeyPrefix(extractor.Name(), extractor.ParamsKey());
  }
  static std::string KeyPrefix(const std::string& name, const std::string& params_key);

  size_t hits() const { return hits_; }
  size_t misses() const { return misses_; }
  ExtractionCacheStats Stats() const;
  const Options& options() const { return options_; }

 private:
  struct Slot;
  // Computes a value; sets *bytes to its ApproxBytes.
  using MakeErased = std::function<Result<std::shared_ptr<const void>>(size_t* bytes)>;
  // The type-erased lookup behind Get: the slot of `key`, filled once by `make`.
  Result<std::shared_ptr<const void>> GetErased(const std::string& key, const std::type_info& type,
                                                const Sample& sample, const MakeErased& make);
  // Moves `slot` to the front of the LRU list (when it is still listed). REQUIRES mutex_ held.
  void TouchLocked(Slot* slot);
  // Lists a just-filled slot and evicts down to the bound. REQUIRES mutex_ held.
  void InsertLocked(const std::string& key, const std::shared_ptr<Slot>& slot, size_t bytes);

  Options options_;
  mutable std::mutex mutex_;  // guards slots_, lru_, bytes_ and the slots' LRU fields
  std::unordered_map<std::string, std::shared_ptr<Slot>> slots_;
  std::list<std::string> lru_;  // keys of filled slots, most recently used first
  size_t bytes_ = 0;
  std::atomic<size_t> hits_{0}, misses_{0}, evictions_{0};
};

/// An extractor that answers from `cache`: same Name(), ParamsKey(), values and errors as `inner`.
template <class T>
class CachingExtractor final : public Extractor<T> {
 public:
  /// REQUIRES: both non-null (checked).
  CachingExtractor(std::shared_ptr<const Extractor<T>> inner, std::shared_ptr<ExtractionCache> cache)
      : inner_(std::move(inner)), cache_(std::move(cache)) {
    PB_CHECK(inner_ != nullptr && cache_ != nullptr);
    key_prefix_ = ExtractionCache::KeyPrefix(*inner_);
  }
  std::string Name() const override { return inner_->Name(); }
  std::string ParamsKey() const override { return inner_->ParamsKey(); }
  /// On a miss `times` gets the inner extractor's stages; on a hit nothing.
  Result<std::shared_ptr<const T>> Extract(const Sample& sample, StageTimes* times) const override {
    return cache_->Get(key_prefix_, *inner_, sample, times);
  }
  const Extractor<T>& inner() const { return *inner_; }
  const std::shared_ptr<ExtractionCache>& cache() const { return cache_; }

 private:
  std::shared_ptr<const Extractor<T>> inner_;
  std::shared_ptr<ExtractionCache> cache_;
  std::string key_prefix_;
};

/// `extractor` served from `cache`: a CachingExtractor, or `extractor` itself when `cache` is null or
/// it already answers from `cache`.
template <class T>
std::shared_ptr<const Extractor<T>> WithCache(std::shared_ptr<const Extractor<T>> extractor,
                                              const std::shared_ptr<ExtractionCache>& cache) {
  if (cache == nullptr) return extractor;
  if (auto* caching = dynamic_cast<const CachingExtractor<T>*>(extractor.get());
      caching != nullptr && caching->cache() == cache) {
    return extractor;
  }
  return std::make_shared<const CachingExtractor<T>>(std::move(extractor), cache);
}

/// Implemented by methods whose per-sample work goes through extractors (pcl_vfh_nn, p01_*_nn,
/// p15_*): the way an experiment hands a method its run's cache without knowing the method.
class ExtractionCacheUser {
 public:
  virtual ~ExtractionCacheUser() = default;
  /// From now on every extractor the method uses is WithCache(extractor, cache): identical values and
  /// errors, hence identical results; only the stage times of cached lookups differ (a hit records no
  /// extractor stages). REQUIRES: cache non-null; not concurrently with Train or Classify.
  virtual void UseExtractionCache(std::shared_ptr<ExtractionCache> cache) = 0;
};

/// Hands `cache` to `method` when it is an ExtractionCacheUser; returns whether it is.
template <class Method>
bool HandExtractionCache(Method* method, const std::shared_ptr<ExtractionCache>& cache) {
  auto* user = dynamic_cast<ExtractionCacheUser*>(method);
  if (user == nullptr || cache == nullptr) return false;
  user->UseExtractionCache(cache);
  return true;
}

// ---------------------------------------------------------------------------------------------------
// Implementation.

struct ExtractionCache::Slot {
  std::mutex mutex;  // held while the value is computed; guards the fields below
  bool done = false;
  Status status;
  std::shared_ptr<const void> value;
  const std::type_info* type = nullptr;
  size_t points = 0;  // the cloud's point count, to check the id precondition
  // Guarded by ExtractionCache::mutex_:
  bool listed = false;
  std::list<std::string>::iterator lru_position;
  size_t bytes = 0;
};

template <class T>
Result<std::shared_ptr<const T>> ExtractionCache::Get(const std::string& key_prefix, const Extractor<T>& extractor,
                                                      const Sample& sample, StageTimes* times) {
  Result<std::shared_ptr<const void>> value =
      GetErased(key_prefix + sample.id, typeid(T), sample, [&](size_t* bytes) -> Result<std::shared_ptr<const void>> {
        Result<std::shared_ptr<const T>> made = extractor.Extract(sample, times);
        if (!made.ok()) return made.status();
        PB_CHECK(made.value() != nullptr) << extractor.Name() << ": Extract returned null";
        *bytes = ApproxBytes(*made.value());
        return std::shared_ptr<const void>(std::move(made).value());
      });
  if (!value.ok()) return value.status();
  return std::static_pointer_cast<const T>(std::move(value).value());
}

}  // namespace perceptbench
