// ExtractionCache (extraction_cache.h): the type-erased slots and the LRU memory bound.
#include "methods/api/extraction_cache.h"

#include "datasets/core/sha256.h"

namespace perceptbench {

namespace {

size_t PointCount(const Sample& s) { return s.cloud ? s.cloud->size() : 0; }

}  // namespace

std::string ExtractionCache::KeyPrefix(const std::string& name, const std::string& params_key) {
  PB_CHECK(name.find('\n') == std::string::npos) << "extractor name with a newline: " << name;
  return name + "\n" + Sha256Hex(params_key) + "\n";
}

Result<std::shared_ptr<const void>> ExtractionCache::GetErased(const std::string& key, const std::type_info& type,
                                                               const Sample& sample, const MakeErased& make) {
  std::shared_ptr<Slot> slot;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    std::shared_ptr<Slot>& entry = slots_[key];
    if (!entry) entry = std::make_shared<Slot>();
    slot = entry;
  }
  std::unique_lock<std::mutex> slot_lock(slot->mutex);
  if (slot->done) {
    ++hits_;
    PB_CHECK(*slot->type == type) << "extraction cache: key \"" << key << "\" holds another value type";
    PB_CHECK(slot->points == PointCount(sample))
        << "extraction cache: sample id \"" << sample.id << "\" names two clouds (" << slot->points << " and "
        << PointCount(sample) << " points)";
    Result<std::shared_ptr<const void>> out =
        slot->status.ok() ? Result<std::shared_ptr<const void>>(slot->value) : slot->status;
    slot_lock.unlock();
    std::lock_guard<std::mutex> lock(mutex_);
    TouchLocked(slot.get());
    return out;
  }
  ++misses_;
  size_t bytes = 0;
  Result<std::shared_ptr<const void>> made = make(&bytes);
  slot->done = true;
  slot->type = &type;
  slot->points = PointCount(sample);
  if (made.ok()) {
    slot->value = made.value();
  } else {
    slot->status = made.status();
    bytes = slot->status.message().size();
  }
  slot_lock.unlock();
  std::lock_guard<std::mutex> lock(mutex_);
  InsertLocked(key, slot, sizeof(Slot) + key.size() + bytes);
  return made;
}

void ExtractionCache::TouchLocked(Slot* slot) {
  if (slot->listed) lru_.splice(lru_.begin(), lru_, slot->lru_position);
}

void ExtractionCache::InsertLocked(const std::string& key, const std::shared_ptr<Slot>& slot, size_t bytes) {
  const auto it = slots_.find(key);
  PB_CHECK(it != slots_.end() && it->second == slot) << "extraction cache: slot of \"" << key << "\" replaced";
  if (bytes > options_.max_bytes) {  // larger than the bound on its own: returned, not kept
    slots_.erase(it);
    ++evictions_;
    return;
  }
  lru_.push_front(key);
  slot->listed = true;
  slot->lru_position = lru_.begin();
  slot->bytes = bytes;
  bytes_ += bytes;
  while (bytes_ > options_.max_bytes && !lru_.empty()) {
    const auto victim = slots_.find(lru_.back());
    PB_CHECK(victim != slots_.end());
    bytes_ -= victim->second->bytes;
    victim->second->listed = false;
    lru_.pop_back();
    slots_.erase(victim);
    ++evictions_;
  }
}

ExtractionCacheStats ExtractionCache::Stats() const {
  ExtractionCacheStats stats;
  stats.hits = hits_;
  stats.misses = misses_;
  stats.evictions = evictions_;
  std::lock_guard<std::mutex> lock(mutex_);
  stats.entries = lru_.size();
  stats.bytes = bytes_;
  return stats;
}

}  // namespace perceptbench
