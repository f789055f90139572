// p15's classifiers over descriptor vectors (paper Sec. V): bin-wise min-max scaling (V-C), the Linear
// Subspace Method (V-A; Watanabe & Pakvasa 1973, ref. [10], as used with C3-HLAC in Kanezaki et al. [9])
// and an RBF C-SVC (V-B; LIBSVM, the paper's ref. [21], in PCL's copy: pcl/ml/svm.h, LIBSVM 3.11). LIBSVM stays in the .cpp; these are
// plain value types, const after training and safe to use from several threads.
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "datasets/core/status.h"
#include "methods/p15_vosch/lsm_moments.h"

namespace perceptbench::p15 {

/// Bin-wise min-max scaling (Sec. V-C): the [min, max] of each bin over the training vectors maps to
/// [0, 1], in training and testing alike (test values may fall outside). A bin constant over the
/// training set maps to 0.
class MinMaxScaler {
 public:
  /// REQUIRES: rows non-empty, all of one length (checked).
  void Fit(const std::vector<std::vector<float>>& rows);
  /// REQUIRES: Fit was called and x has its length (checked).
  Eigen::VectorXd Apply(const std::vector<float>& x) const;
  /// Identity scaling of `dims` bins (scaling disabled).
  void SetIdentity(int dims);
  int dims() const { return static_cast<int>(min_.size()); }
  /// Per bin: the training minimum m and 1 / (max - min) (0 for a constant bin); Apply(x) = (x - m) * that.
  const Eigen::VectorXd& min() const { return min_; }
  const Eigen::VectorXd& inv_range() const { return inv_range_; }

 private:
  Eigen::VectorXd min_, inv_range_;
};

/// Linear Subspace Method (Sec. V-A). Training vectors x (already scaled) are first compressed by PCA
/// to d dimensions (z = W^T x, W = top-d eigenvectors of the autocorrelation (1/N) sum x x^T over
/// every training vector of every class; uncentred so that the projection of an additive histogram
/// stays additive, a choice: the paper says only "PCA"); d = 0 keeps the vectors uncompressed (the
/// paper's GRSD2). Each class keeps the top c eigenvectors P_i of its autocorrelation matrix
/// R_i = (1/N_i) sum z z^T (in both eigen-solves, eigenvalues <= relative_eigenvalue_cut x the largest
/// are dropped, so a class spanning fewer than c dimensions keeps fewer; EigenvalueCutForFloatInput
/// gives the cut). Similarity y_i = ||P_i^T z|| / ||z|| in [0, 1].
/// The relative eigenvalue cut at which an autocorrelation R = (1/N) X^T X of vectors with `bins`
/// entries, each known to a relative precision `unit_roundoff`, has reached its numerical rank: with
/// ||dX||_2 <= ||dX||_F <= u ||X||_F <= u sqrt(bins) ||X||_2, Weyl's inequality moves every eigenvalue
/// by up to ||dR||_2 <= 2 u sqrt(bins) lambda_max (first order), so an eigenvalue below that is not
/// resolved by the data. Returns 2 unit_roundoff sqrt(bins). REQUIRES: bins >= 1, unit_roundoff >= 0.
double EigenvalueCutForFloatInput(int bins, double unit_roundoff);

class LinearSubspaceModel {
 public:
  /// Raw vectors `rows[k]` of class `classes[k]` in [0, num_classes), scaled by `scaler` on the fly
  /// (the rows can be many: 7 cm subdivisions of every training view). Errors (kInvalidInput): no
  /// rows, a class without any row, all rows zero. REQUIRES: rows of the scaler's length (checked),
  /// pca_dims >= 0, subspace_dims >= 1, relative_eigenvalue_cut in [0, 1).
  Status Train(const std::vector<std::vector<float>>& rows, const std::vector<int>& classes, int num_classes,
               const MinMaxScaler& scaler, int pca_dims, int subspace_dims, double relative_eigenvalue_cut);
  /// The same from the unscaled moments of the rows (lsm_moments.h; Train = this on
  /// LsmClassMoments::Of(rows)): the scaled autocorrelations follow from them, the PCA's as
  /// D (S - s m^T - m s^T + N m m^T) D / N over all classes (sums and minima m about the moments'
  /// origin), each class's projected as U^T (...) U with
  /// U = D W, then eigen-solved. Errors: a class of zero count, all vectors zero. REQUIRES: the
  /// scaler's length = moments.dims(), the rest as Train.
  Status TrainFromMoments(const LsmClassMoments& moments, const MinMaxScaler& scaler, int pca_dims, int subspace_dims,
                          double relative_eigenvalue_cut);
  /// The c-independent part of TrainFromMoments (lsm_moments.h's LsmBasis); errors as there.
  static Result<LsmBasis> ComputeBasis(const LsmClassMoments& moments, const MinMaxScaler& scaler, int pca_dims,
                                       double relative_eigenvalue_cut);
  /// The model of dimension c = subspace_dims from a basis: TrainFromMoments = ComputeBasis, then this
  /// (identical results). REQUIRES: subspace_dims >= 1, a basis of at least one class.
  void TrainFromBasis(const LsmBasis& basis, int subspace_dims);
  /// Similarity to each class (0 for all when x is zero). REQUIRES: trained, x of the trained length.
  std::vector<double> Similarities(const Eigen::VectorXd& x) const;
  bool trained() const { return num_classes_ > 0; }
  /// Dimensions actually used: d (after capping at the input length) and each class's c.
  int pca_dims() const { return static_cast<int>(projection_.cols()); }
  const std::vector<int>& subspace_dims() const { return class_dims_; }

 private:
  bool compress_ = false;
  Eigen::MatrixXd projection_;  // input dims x d (W); unused when !compress_
  Eigen::MatrixXd stacked_;     // (sum_i c_i) x d: the P_i^T stacked
  std::vector<int> class_dims_, class_offset_;
  int num_classes_ = 0;
};

/// C-SVC with an RBF kernel exp(-gamma ||x - y||^2), trained by LIBSVM (svm_train: SMO, one-vs-one,
/// each binary problem solved until the maximal KKT violation is below `tolerance`). Classify returns a
/// score per class: its one-vs-one votes (as LIBSVM's svm_predict counts them: pair (i, j) votes i when
/// the decision value is > 0) plus, as a tie-break strictly inside (-0.5, 0.5), 0.5 tanh of the mean
/// decision value in the class's favour. argmax = LIBSVM's prediction up to equal votes (LIBSVM takes
/// the first class in its own order, ours the larger mean decision value).
class RbfSvmModel {
 public:
  struct Options {
    double gamma = 0.0078125;  // RBF gamma
    double cost = 128.0;       // C
    double tolerance = 1e-3;   // LIBSVM's stopping tolerance (svm-train -e, its default)
    bool shrinking = true;     // LIBSVM's shrinking heuristic (svm-train -h, default on)
    double cache_mb = 100.0;   // kernel cache, MB (svm-train -m, its default)
  };
  /// What svm_train reported: per binary problem, the SMO iterations it took to reach `tolerance`
  /// (LIBSVM 3.11 has no iteration cap; capped_problems counts cap warnings of later versions).
  struct TrainingStats {
    int binary_problems = 0;
    long long total_iterations = 0;
    long long max_iterations = 0;   // of one binary problem
    int capped_problems = 0;        // problems that stopped at the cap
  };
  /// Errors: no vectors, a class without vectors, parameters LIBSVM rejects. One class only: every
  /// query gets that class (no SVM is trained).
  Status Train(const std::vector<std::vector<float>>& rows, const std::vector<int>& classes, int num_classes,
               const MinMaxScaler& scaler, const Options& options);
  std::vector<double> Scores(const Eigen::VectorXd& x) const;
  /// LIBSVM's own prediction (svm_predict, class index) of x, for tests. REQUIRES: trained.
  int PredictWithLibsvm(const Eigen::VectorXd& x) const;
  bool trained() const { return num_classes_ > 0; }
  /// The last Train's solver report (zeros for one class).
  const TrainingStats& stats() const { return stats_; }

 private:
  struct LibsvmModel;
  void ExtractModel(int dims, LibsvmModel* owned);
  int num_classes_ = 0;
  double gamma_ = 0.0;
  Eigen::MatrixXd support_;  // support vectors, one per row
  struct Pair {
    int i, j;
    double rho;
    std::vector<int> sv;
    std::vector<double> alpha;
  };
  std::vector<Pair> pairs_;
  TrainingStats stats_;
  std::shared_ptr<const LibsvmModel> libsvm_;  // kept for PredictWithLibsvm
};

}  // namespace perceptbench::p15
