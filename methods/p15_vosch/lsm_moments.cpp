#include "methods/p15_vosch/lsm_moments.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <utility>

#include "datasets/core/check.h"

namespace perceptbench::p15 {

LsmClassMoments LsmClassMoments::Of(const std::vector<std::vector<float>>& rows, const std::vector<int>& classes,
                                    int num_classes, int dims, const Eigen::VectorXd* origin) {
  PB_CHECK(rows.size() == classes.size()) << rows.size() << " rows, " << classes.size() << " classes";
  PB_CHECK(num_classes >= 1 && dims >= 1) << "classes " << num_classes << ", dims " << dims;
  LsmClassMoments m;
  if (origin != nullptr) {
    PB_CHECK(origin->size() == dims) << "origin of " << origin->size() << " values, expected " << dims;
    m.origin = *origin;
  } else {
    m.origin = Eigen::VectorXd::Zero(dims);
    for (size_t k = 0; k < rows.size(); ++k) {
      PB_CHECK(rows[k].size() == size_t(dims)) << "row of " << rows[k].size() << " values, expected " << dims;
      for (int b = 0; b < dims; ++b) m.origin[b] = k == 0 ? double(rows[k][b]) : std::min(m.origin[b], double(rows[k][b]));
    }
  }
  m.count.assign(num_classes, 0.0);
  m.sum.assign(num_classes, Eigen::VectorXd::Zero(dims));
  m.outer.assign(num_classes, Eigen::MatrixXd::Zero(dims, dims));
  std::vector<std::vector<size_t>> members(num_classes);
  for (size_t k = 0; k < rows.size(); ++k) {
    PB_CHECK(classes[k] >= 0 && classes[k] < num_classes) << "class " << classes[k];
    PB_CHECK(rows[k].size() == size_t(dims)) << "row of " << rows[k].size() << " values, expected " << dims;
    members[classes[k]].push_back(k);
  }
  constexpr size_t kChunk = 256;
  Eigen::MatrixXd chunk;
  for (int c = 0; c < num_classes; ++c) {
    const std::vector<size_t>& of = members[c];
    for (size_t start = 0; start < of.size(); start += kChunk) {
      const size_t n = std::min(kChunk, of.size() - start);
      chunk.resize(dims, n);  // one row per column
      for (size_t r = 0; r < n; ++r) {
        const std::vector<float>& x = rows[of[start + r]];
        for (int b = 0; b < dims; ++b) chunk(b, r) = double(x[b]) - m.origin[b];
      }
      m.outer[c].selfadjointView<Eigen::Lower>().rankUpdate(chunk);
      m.sum[c] += chunk.rowwise().sum();
    }
    m.count[c] = double(of.size());
    m.outer[c] = m.outer[c].selfadjointView<Eigen::Lower>();
  }
  return m;
}

void LsmClassMoments::Subtract(const LsmClassMoments& other) {
  PB_CHECK(other.num_classes() == num_classes() && other.dims() == dims())
      << other.num_classes() << " x " << other.dims() << " moments from " << num_classes() << " x " << dims();
  PB_CHECK(other.origin == origin) << "moments about different origins";
  for (int c = 0; c < num_classes(); ++c) {
    count[c] -= other.count[c];
    sum[c] -= other.sum[c];
    outer[c] -= other.outer[c];
  }
}

size_t ApproxBytes(const LsmClassMoments& m) {
  const size_t d = size_t(m.dims());
  return sizeof(m) + d * sizeof(double) + m.count.size() * (sizeof(double) * (1 + d + d * d) + 2 * sizeof(Eigen::MatrixXd));
}

// The kept references' bytes at the time of the call. The extraction cache measures its entries once,
// when they are made (an empty store), so the store bounds its references itself (max_reference_bytes).
size_t ApproxBytes(const LsmMomentsStore& store) { return sizeof(LsmMomentsStore) + store.stats().reference_bytes; }

LsmMomentsStore::LsmMomentsStore(size_t max_reference_bytes) : max_reference_bytes_(max_reference_bytes) {}

LsmMomentsStore::~LsmMomentsStore() {
  if (std::getenv("PERCEPTBENCH_LSM_STORE_LOG") == nullptr) return;
  const Stats s = stats();
  std::fprintf(stderr,
               "p15 LSM moments store: %d references (%.1f MB), %d keys over the bound, %d same set, %d subtracted, "
               "%d accumulated\n",
               s.references, double(s.reference_bytes) / 1e6, s.not_kept, s.same_set, s.subtracted, s.accumulated);
}

LsmMomentsStore::Stats LsmMomentsStore::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

Result<std::shared_ptr<const LsmClassMoments>> LsmMomentsStore::Moments(
    const std::string& rows_key, const std::vector<LabeledSample>& training, const std::vector<int>& classes,
    const std::vector<std::string>& labels, const std::function<LsmClassMoments()>& accumulate,
    const RowsOf& rows_of) const {
  PB_CHECK(training.size() == classes.size());
  std::shared_ptr<Slot> slot;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    std::shared_ptr<Slot>& s = slots_[rows_key];
    if (!s) s = std::make_shared<Slot>();
    slot = s;
  }
  std::shared_ptr<const Reference> reference;
  {
    std::lock_guard<std::mutex> lock(slot->mutex);
    if (!slot->decided) {
      slot->decided = true;
      auto moments = std::make_shared<const LsmClassMoments>(accumulate());
      const size_t bytes = ApproxBytes(*moments);
      std::lock_guard<std::mutex> store_lock(mutex_);  // lock order: a slot's, then the store's
      if (stats_.reference_bytes + bytes > max_reference_bytes_) {
        ++stats_.not_kept;
        return std::shared_ptr<const LsmClassMoments>(std::move(moments));
      }
      auto made = std::make_shared<Reference>();
      for (size_t k = 0; k < training.size(); ++k) made->members.emplace(training[k].sample.id, std::make_pair(training[k].sample, classes[k]));
      made->labels = labels;
      made->moments = std::move(moments);
      slot->reference = made;
      ++stats_.references;
      stats_.reference_bytes += bytes;
      references_.insert(made->moments.get());
      return made->moments;
    }
    reference = slot->reference;
  }
  const auto count = [this](int Stats::*field) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++(stats_.*field);
  };
  if (!reference) {
    count(&Stats::accumulated);
    return std::make_shared<const LsmClassMoments>(accumulate());
  }
  // A subset of the reference with the same labels (and each view in its reference class)?
  bool subset = reference->labels == labels;
  std::set<std::string> ids;
  for (size_t k = 0; subset && k < training.size(); ++k) {
    const auto it = reference->members.find(training[k].sample.id);
    subset = it != reference->members.end() && it->second.second == classes[k] && ids.insert(it->first).second;
  }
  if (!subset) {
    count(&Stats::accumulated);
    return std::make_shared<const LsmClassMoments>(accumulate());
  }
  if (ids.size() == reference->members.size()) {
    count(&Stats::same_set);
    return reference->moments;
  }
  count(&Stats::subtracted);
  // The reference's moments minus those of the views this set lacks.
  std::vector<std::vector<float>> lacking;
  std::vector<int> lacking_classes;
  for (const auto& [id, member] : reference->members) {
    if (ids.count(id)) continue;
    PB_ASSIGN_OR_RETURN(std::vector<std::vector<float>> rows, rows_of(member.first));
    for (auto& r : rows) {
      lacking.push_back(std::move(r));
      lacking_classes.push_back(member.second);
    }
  }
  auto moments = std::make_shared<LsmClassMoments>(*reference->moments);
  if (!lacking.empty()) {
    moments->Subtract(
        LsmClassMoments::Of(lacking, lacking_classes, moments->num_classes(), moments->dims(), &moments->origin));
  }
  return std::shared_ptr<const LsmClassMoments>(std::move(moments));
}

Result<std::shared_ptr<const LsmBasis>> LsmMomentsStore::Basis(
    const std::shared_ptr<const LsmClassMoments>& moments, const Eigen::VectorXd& min,
    const Eigen::VectorXd& inv_range, int pca_dims, double cut,
    const std::function<Result<LsmBasis>()>& compute) const {
  const auto made = [&]() -> Result<std::shared_ptr<const LsmBasis>> {
    PB_ASSIGN_OR_RETURN(LsmBasis basis, compute());
    return std::shared_ptr<const LsmBasis>(std::make_shared<const LsmBasis>(std::move(basis)));
  };
  std::shared_ptr<std::mutex> entry_mutex;
  size_t at = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!references_.count(moments.get())) return made();
    for (at = 0; at < bases_.size(); ++at) {
      const KeptBasis& k = bases_[at];
      if (k.moments == moments.get() && k.pca_dims == pca_dims && k.cut == cut && k.min == min &&
          k.inv_range == inv_range) {
        break;
      }
    }
    if (at == bases_.size()) {
      bases_.push_back({moments.get(), min, inv_range, pca_dims, cut, std::make_shared<std::mutex>(), nullptr});
    }
    entry_mutex = bases_[at].mutex;
  }
  std::lock_guard<std::mutex> entry_lock(*entry_mutex);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (bases_[at].basis) return bases_[at].basis;
  }
  PB_ASSIGN_OR_RETURN(std::shared_ptr<const LsmBasis> basis, made());
  std::lock_guard<std::mutex> lock(mutex_);
  bases_[at].basis = basis;
  return basis;
}

}  // namespace perceptbench::p15
