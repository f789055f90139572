// The sufficient statistics of p15's Linear Subspace Method (subspace_models.h) and their reuse across
// trainings on overlapping sets (leave-one-out folds, Table III's c = 10..90 entries).
//
// The LSM needs, of the min-max-scaled training vectors x' = D (x - m) (D = diag(1 / range)), the
// autocorrelation of all of them (PCA) and of each class. Both follow from the unscaled per-class
// count N_i, sum s_i and sum of outer products S_i: sum x' x'^T = D (S_i - s_i m^T - m s_i^T + N_i m m^T) D.
// Unscaled sums are additive over views, so the sums of a fold are those of a larger set minus those
// of the views it lacks, whatever the fold's scaling.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "datasets/core/status.h"
#include "methods/api/sample.h"

namespace perceptbench::p15 {

/// Per class i: count N_i, sum s_i and sum of outer products S_i (symmetric, both triangles) of the
/// unscaled training vectors taken about a per-bin `origin` o (x - o): with o at the bins' minima the
/// centring at a fold's scaler minima m subtracts D (m - o) terms that are small next to the spread,
/// where about 0 it would cancel the large common part of histogram bins.
struct LsmClassMoments {
  Eigen::VectorXd origin;
  std::vector<double> count;
  std::vector<Eigen::VectorXd> sum;
  std::vector<Eigen::MatrixXd> outer;

  int num_classes() const { return static_cast<int>(count.size()); }
  int dims() const { return sum.empty() ? 0 : static_cast<int>(sum.front().size()); }
  /// The moments of `rows` (each of `dims` entries) of classes `classes[k]` in [0, num_classes) about
  /// `origin` (null: the rows' per-bin minima); outer products by blocked rank updates (256 rows at a
  /// time), in row order within a class. REQUIRES: rows.size() == classes.size(), rows and origin of
  /// length dims (checked).
  static LsmClassMoments Of(const std::vector<std::vector<float>>& rows, const std::vector<int>& classes,
                            int num_classes, int dims, const Eigen::VectorXd* origin = nullptr);
  /// this -= other, class by class. REQUIRES: same classes, dims and origin (checked).
  void Subtract(const LsmClassMoments& other);
};

/// Approximate heap footprint, bytes.
size_t ApproxBytes(const LsmClassMoments& m);

/// The part of an LSM training that does not depend on the subspace dimension c: the PCA projection
/// W (input dims x d; the identity when not compressed) and, per class, every eigenvector of its
/// autocorrelation above the eigenvalue cut (columns, largest eigenvalue first, at most d). A model
/// with dimension c keeps the first min(c, columns) of each class.
struct LsmBasis {
  bool compress = false;
  Eigen::MatrixXd projection;
  std::vector<Eigen::MatrixXd> class_vectors;
};

/// Moments of training sets, reused across trainings that share their training rows (the same
/// descriptor rows extractor: descriptor kind, Otsu thresholds, subdivisions; `rows_key`). Per rows key
/// the first training set whose moments are asked for becomes the reference: a later set with the
/// same labels that is a subset of it gets the reference's moments minus those of the views it lacks
/// (the same set: the reference's moments themselves); any other set gets its own, not kept.
/// The p15 families train the model of every view before its leave-one-out folds, so the reference is
/// the full set and each fold's moments are the full set's minus its held-out views'. A subtracted sum
/// equals the directly accumulated one up to floating-point rounding (similarities within 1e-9 on
/// the tested sets). Thread-safe; trainings of one rows key wait for the first one's reference.
/// Memory: the kept references' moments (num_classes x bins^2 doubles per rows key: 63 x 981^2 x 8
/// bytes = 485 MB for C3-HLAC) live as long as the store, at most `max_reference_bytes` of them
/// (ApproxBytes): a rows key's first set that would exceed it gets its own moments, not kept, and the
/// key's later sets are accumulated directly. The earliest references (the full sets) are kept, so the
/// bound changes which later sets are recomputed, not their moments.
class LsmMomentsStore {
 public:
  /// Half the run's extraction cache bound (4 GiB), on top of it: room for the full-set references of
  /// Table II's LSM descriptors (C3-HLAC, ConVOSCH, VOSCH, GRSD2). The cache counts the store when it
  /// is made (empty), so a run's descriptor memory is at most the cache bound plus this bound.
  static constexpr size_t kDefaultMaxReferenceBytes = size_t(2) << 30;
  /// How the store answered Moments calls.
  struct Stats {
    int references = 0;    // rows keys whose first set became a kept reference
    int not_kept = 0;      // rows keys whose first set was over the byte bound
    int same_set = 0;      // the reference's own set again
    int subtracted = 0;    // a subset: reference minus the lacking views
    int accumulated = 0;   // anything else (not a subset, other labels, a key over the bound)
    size_t reference_bytes = 0;  // ApproxBytes of the kept references' moments
  };

  explicit LsmMomentsStore(size_t max_reference_bytes = kDefaultMaxReferenceBytes);
  /// With PERCEPTBENCH_LSM_STORE_LOG set, writes stats() to stderr.
  ~LsmMomentsStore();
  Stats stats() const;

  /// The rows one training sample contributes (its cached training rows).
  using RowsOf = std::function<Result<std::vector<std::vector<float>>>(const Sample&)>;
  /// The moments of `training` (class of sample k: `classes[k]`, index into the sorted `labels`).
  /// `accumulate` computes them directly from the training rows; `rows_of` gives the rows of a
  /// reference view the set lacks. Errors: those of `rows_of`.
  Result<std::shared_ptr<const LsmClassMoments>> Moments(const std::string& rows_key,
                                                         const std::vector<LabeledSample>& training,
                                                         const std::vector<int>& classes,
                                                         const std::vector<std::string>& labels,
                                                         const std::function<LsmClassMoments()>& accumulate,
                                                         const RowsOf& rows_of) const;
  /// The basis of `moments` under the scaling (min, inv_range), PCA dimension and cut. For moments
  /// this store returned as a reference (the same set: Table III's c = 10..90 entries) it is computed
  /// by `compute` once per scaling, d and cut and kept; otherwise `compute` runs every time.
  Result<std::shared_ptr<const LsmBasis>> Basis(const std::shared_ptr<const LsmClassMoments>& moments,
                                                const Eigen::VectorXd& min, const Eigen::VectorXd& inv_range,
                                                int pca_dims, double cut,
                                                const std::function<Result<LsmBasis>()>& compute) const;

 private:
  struct Reference {
    std::map<std::string, std::pair<Sample, int>> members;  // sample id -> (sample, class index)
    std::vector<std::string> labels;
    std::shared_ptr<const LsmClassMoments> moments;
  };
  struct Slot {
    std::mutex mutex;  // held while the reference is computed
    bool decided = false;  // the first set came: `reference` is set, or null when over the bound
    std::shared_ptr<const Reference> reference;
  };
  const size_t max_reference_bytes_;
  mutable Stats stats_;  // guarded by mutex_
  // Internally synchronised: a store is shared as a const value of the run's extraction cache.
  mutable std::mutex mutex_;  // guards slots_, bases_, references_, stats_
  mutable std::map<std::string, std::shared_ptr<Slot>> slots_;
  struct KeptBasis {
    const LsmClassMoments* moments;
    Eigen::VectorXd min, inv_range;
    int pca_dims;
    double cut;
    std::shared_ptr<std::mutex> mutex;  // held while the basis is computed
    std::shared_ptr<const LsmBasis> basis;
  };
  mutable std::vector<KeptBasis> bases_;                      // guarded by mutex_
  mutable std::set<const LsmClassMoments*> references_;  // the references' moments; guarded by mutex_
};

/// Approximate heap footprint of the store's bookkeeping (not its references' moments, which are
/// shared with the trainings that hold them), bytes.
size_t ApproxBytes(const LsmMomentsStore& store);

}  // namespace perceptbench::p15
