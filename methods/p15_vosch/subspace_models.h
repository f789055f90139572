// p15's classifiers over descriptor vectors (paper Sec. V): bin-wise min-max scaling (V-C), the Linear
// Subspace Method (V-A; Watanabe & Pakvasa 1973, ref. [10], as used with C3-HLAC in Kanezaki et al. [9])
// and an RBF C-SVC (V-B; OpenCV's cv::ml::SVM, the LIBSVM algorithm of ref. [21]). OpenCV stays in
// the .cpp; these are plain value types, const after training and safe to use from several threads.
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "datasets/core/status.h"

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

 private:
  Eigen::VectorXd min_, inv_range_;
};

/// Linear Subspace Method (Sec. V-A). Training vectors x (already scaled) are first compressed by PCA
/// to d dimensions (z = W^T x, W = top-d eigenvectors of the autocorrelation (1/N) sum x x^T over
/// every training vector of every class; uncentred so that the projection of an additive histogram
/// stays additive, a choice: the paper says only "PCA"); d = 0 keeps the vectors uncompressed (the
/// paper's GRSD2). Each class keeps the top c eigenvectors P_i of its autocorrelation matrix
/// R_i = (1/N_i) sum z z^T (eigenvalues <= 1e-12 x the largest are dropped, so a class spanning fewer
/// than c dimensions keeps fewer). Similarity y_i = ||P_i^T z|| / ||z|| in [0, 1].
class LinearSubspaceModel {
 public:
  /// Raw vectors `rows[k]` of class `classes[k]` in [0, num_classes), scaled by `scaler` on the fly
  /// (the rows can be many: 7 cm subdivisions of every training view). Errors (kInvalidInput): no
  /// rows, a class without any row, all rows zero. REQUIRES: rows of the scaler's length (checked),
  /// pca_dims >= 0, subspace_dims >= 1.
  Status Train(const std::vector<std::vector<float>>& rows, const std::vector<int>& classes, int num_classes,
               const MinMaxScaler& scaler, int pca_dims, int subspace_dims);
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

/// C-SVC with an RBF kernel exp(-gamma ||x - y||^2) (cv::ml::SVM). Classify returns a score per
/// class: its one-vs-one votes (as OpenCV's predict counts them: pair (i, j), i < j, votes i when the
/// decision value is > 0) plus, as a tie-break strictly inside (-0.5, 0.5), 0.5 tanh of the mean
/// decision value in the class's favour. argmax = OpenCV's prediction (first class on equal votes)
/// up to ties of the tie-break.
class RbfSvmModel {
 public:
  struct Options {
    double gamma = 0.0078125;  // RBF gamma
    double cost = 128.0;       // C
    int max_iterations = 1000;         // cv::TermCriteria::MAX_ITER (OpenCV's SVM default)
    double epsilon = 1.1920929e-07;    // cv::TermCriteria::EPS (OpenCV's SVM default, FLT_EPSILON)
  };
  /// Errors: no vectors, a class without vectors; kInternal when OpenCV throws. One class only: every
  /// query gets that class (no SVM is trained).
  Status Train(const std::vector<std::vector<float>>& rows, const std::vector<int>& classes, int num_classes,
               const MinMaxScaler& scaler, const Options& options);
  std::vector<double> Scores(const Eigen::VectorXd& x) const;
  /// OpenCV's own prediction (class index) of x, for tests. REQUIRES: trained.
  int PredictWithOpenCv(const Eigen::VectorXd& x) const;
  bool trained() const { return num_classes_ > 0; }

 private:
  struct OpenCvModel;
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
  std::shared_ptr<const OpenCvModel> opencv_;  // kept for PredictWithOpenCv
};

}  // namespace perceptbench::p15
