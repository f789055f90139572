#include "methods/p15_vosch/subspace_models.h"

#include <Eigen/Eigenvalues>
#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <string>

#include "datasets/core/check.h"

namespace perceptbench::p15 {

// ---------------------------------------------------------------------------------------------------
// MinMaxScaler

void MinMaxScaler::Fit(const std::vector<std::vector<float>>& rows) {
  PB_CHECK(!rows.empty()) << "MinMaxScaler::Fit without rows";
  const size_t dims = rows.front().size();
  Eigen::VectorXd lo = Eigen::VectorXd::Constant(dims, std::numeric_limits<double>::infinity());
  Eigen::VectorXd hi = Eigen::VectorXd::Constant(dims, -std::numeric_limits<double>::infinity());
  for (const auto& r : rows) {
    PB_CHECK(r.size() == dims) << "row of " << r.size() << " values, expected " << dims;
    for (size_t b = 0; b < dims; ++b) {
      lo[b] = std::min(lo[b], double(r[b]));
      hi[b] = std::max(hi[b], double(r[b]));
    }
  }
  min_ = lo;
  inv_range_.resize(dims);
  for (size_t b = 0; b < dims; ++b) inv_range_[b] = hi[b] > lo[b] ? 1.0 / (hi[b] - lo[b]) : 0.0;
}

void MinMaxScaler::SetIdentity(int dims) {
  min_ = Eigen::VectorXd::Zero(dims);
  inv_range_ = Eigen::VectorXd::Ones(dims);
}

Eigen::VectorXd MinMaxScaler::Apply(const std::vector<float>& x) const {
  PB_CHECK(x.size() == size_t(min_.size())) << "vector of " << x.size() << " values, scaler fitted on " << min_.size();
  Eigen::VectorXd out(x.size());
  for (size_t b = 0; b < x.size(); ++b) out[b] = (double(x[b]) - min_[b]) * inv_range_[b];
  return out;
}

// ---------------------------------------------------------------------------------------------------
// LinearSubspaceModel

namespace {

/// Top-k eigenvectors (columns, largest eigenvalue first) of a symmetric matrix, dropping those whose
/// eigenvalue is <= 1e-12 x the largest (or <= 0).
Eigen::MatrixXd TopEigenvectors(const Eigen::MatrixXd& sym, int k) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(sym);
  const Eigen::VectorXd& values = solver.eigenvalues();  // ascending
  const int n = static_cast<int>(values.size());
  const double largest = n > 0 ? values[n - 1] : 0.0;
  std::vector<int> keep;
  for (int i = n - 1; i >= 0 && static_cast<int>(keep.size()) < k; --i) {
    if (!(values[i] > 1e-12 * largest) || !(values[i] > 0.0)) break;
    keep.push_back(i);
  }
  Eigen::MatrixXd out(sym.rows(), keep.size());
  for (size_t c = 0; c < keep.size(); ++c) {
    Eigen::VectorXd v = solver.eigenvectors().col(keep[c]);
    // Deterministic sign: largest-magnitude component positive.
    Eigen::Index arg;
    v.cwiseAbs().maxCoeff(&arg);
    if (v[arg] < 0) v = -v;
    out.col(c) = v;
  }
  return out;
}

Status CheckTrainingSet(const std::vector<std::vector<float>>& vectors, const std::vector<int>& classes,
                        int num_classes, const char* what) {
  if (vectors.empty()) return InvalidInput(std::string(what) + ": no training vectors");
  PB_CHECK(vectors.size() == classes.size()) << vectors.size() << " vectors, " << classes.size() << " classes";
  PB_CHECK(num_classes >= 1);
  std::vector<int> count(num_classes, 0);
  for (size_t k = 0; k < vectors.size(); ++k) {
    PB_CHECK(vectors[k].size() == vectors.front().size()) << "training vectors of different lengths";
    PB_CHECK(classes[k] >= 0 && classes[k] < num_classes) << "class " << classes[k];
    count[classes[k]] += 1;
  }
  for (int c = 0; c < num_classes; ++c) {
    if (count[c] == 0) return InvalidInput(std::string(what) + ": class " + std::to_string(c) + " has no vectors");
  }
  return Status::Ok();
}

}  // namespace

Status LinearSubspaceModel::Train(const std::vector<std::vector<float>>& vectors, const std::vector<int>& classes,
                                  int num_classes, const MinMaxScaler& scaler, int pca_dims, int subspace_dims) {
  PB_CHECK(pca_dims >= 0 && subspace_dims >= 1) << "pca_dims " << pca_dims << ", subspace_dims " << subspace_dims;
  PB_RETURN_IF_ERROR(CheckTrainingSet(vectors, classes, num_classes, "LSM"));
  const int input_dims = static_cast<int>(vectors.front().size());
  compress_ = pca_dims > 0 && pca_dims < input_dims;
  const int d = compress_ ? pca_dims : input_dims;

  // ---- PCA over every training vector (autocorrelation, accumulated in chunks) ----
  if (compress_) {
    Eigen::MatrixXd auto_corr = Eigen::MatrixXd::Zero(input_dims, input_dims);
    constexpr size_t kChunk = 1024;
    Eigen::MatrixXd chunk;
    for (size_t start = 0; start < vectors.size(); start += kChunk) {
      const size_t rows = std::min(kChunk, vectors.size() - start);
      chunk.resize(rows, input_dims);
      for (size_t r = 0; r < rows; ++r) chunk.row(r) = scaler.Apply(vectors[start + r]).transpose();
      auto_corr.selfadjointView<Eigen::Lower>().rankUpdate(chunk.transpose());
    }
    auto_corr = auto_corr.selfadjointView<Eigen::Lower>();
    auto_corr /= double(vectors.size());
    projection_ = TopEigenvectors(auto_corr, d);
    if (projection_.cols() == 0) return InvalidInput("LSM: the training vectors are all zero");
  } else {
    projection_ = Eigen::MatrixXd::Identity(input_dims, input_dims);
  }
  const int used_d = static_cast<int>(projection_.cols());

  // ---- per-class subspaces ----
  std::vector<Eigen::MatrixXd> corr(num_classes, Eigen::MatrixXd::Zero(used_d, used_d));
  std::vector<int> count(num_classes, 0);
  for (size_t k = 0; k < vectors.size(); ++k) {
    const Eigen::VectorXd x = scaler.Apply(vectors[k]);
    const Eigen::VectorXd z = compress_ ? Eigen::VectorXd(projection_.transpose() * x) : x;
    corr[classes[k]].selfadjointView<Eigen::Lower>().rankUpdate(z);
    count[classes[k]] += 1;
  }
  std::vector<Eigen::MatrixXd> bases(num_classes);
  int total = 0;
  class_dims_.assign(num_classes, 0);
  class_offset_.assign(num_classes, 0);
  for (int c = 0; c < num_classes; ++c) {
    Eigen::MatrixXd r = corr[c].selfadjointView<Eigen::Lower>();
    r /= double(count[c]);
    bases[c] = TopEigenvectors(r, std::min(subspace_dims, used_d));
    class_offset_[c] = total;
    class_dims_[c] = static_cast<int>(bases[c].cols());
    total += class_dims_[c];
  }
  stacked_.resize(total, used_d);
  for (int c = 0; c < num_classes; ++c) {
    if (class_dims_[c] > 0) stacked_.middleRows(class_offset_[c], class_dims_[c]) = bases[c].transpose();
  }
  num_classes_ = num_classes;
  return Status::Ok();
}

std::vector<double> LinearSubspaceModel::Similarities(const Eigen::VectorXd& x) const {
  PB_CHECK(trained()) << "LinearSubspaceModel used before Train";
  PB_CHECK(x.size() == projection_.rows()) << "vector of " << x.size() << ", trained on " << projection_.rows();
  std::vector<double> sims(num_classes_, 0.0);
  const Eigen::VectorXd z = compress_ ? Eigen::VectorXd(projection_.transpose() * x) : x;
  const double norm = z.norm();
  if (!(norm > 0.0) || !std::isfinite(norm)) return sims;
  const Eigen::VectorXd proj = stacked_ * z;
  for (int c = 0; c < num_classes_; ++c) {
    sims[c] = class_dims_[c] > 0 ? proj.segment(class_offset_[c], class_dims_[c]).norm() / norm : 0.0;
  }
  return sims;
}

// ---------------------------------------------------------------------------------------------------
// RbfSvmModel

struct RbfSvmModel::OpenCvModel {
  cv::Ptr<cv::ml::SVM> svm;
};

Status RbfSvmModel::Train(const std::vector<std::vector<float>>& vectors, const std::vector<int>& classes,
                          int num_classes, const MinMaxScaler& scaler, const Options& options) {
  PB_RETURN_IF_ERROR(CheckTrainingSet(vectors, classes, num_classes, "SVM"));
  const int dims = static_cast<int>(vectors.front().size());
  if (num_classes == 1) {
    num_classes_ = 1;
    gamma_ = options.gamma;
    support_.resize(0, dims);
    pairs_.clear();
    opencv_.reset();
    return Status::Ok();
  }
  try {
    cv::Mat samples(static_cast<int>(vectors.size()), dims, CV_32F);
    cv::Mat responses(static_cast<int>(vectors.size()), 1, CV_32S);
    for (size_t k = 0; k < vectors.size(); ++k) {
      const Eigen::VectorXd x = scaler.Apply(vectors[k]);
      for (int b = 0; b < dims; ++b) samples.at<float>(int(k), b) = static_cast<float>(x[b]);
      responses.at<int>(int(k)) = classes[k];
    }
    cv::Ptr<cv::ml::SVM> svm = cv::ml::SVM::create();
    svm->setType(cv::ml::SVM::C_SVC);
    svm->setKernel(cv::ml::SVM::RBF);
    svm->setGamma(options.gamma);
    svm->setC(options.cost);
    svm->setTermCriteria(
        cv::TermCriteria(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS, options.max_iterations, options.epsilon));
    if (!svm->train(cv::ml::TrainData::create(samples, cv::ml::ROW_SAMPLE, responses))) {
      return InternalError("SVM: cv::ml::SVM::train failed");
    }
    const cv::Mat sv = svm->getSupportVectors();
    Eigen::MatrixXd support(sv.rows, dims);
    for (int r = 0; r < sv.rows; ++r) {
      for (int b = 0; b < dims; ++b) support(r, b) = sv.at<float>(r, b);
    }
    std::vector<Pair> pairs;
    int df = 0;
    for (int i = 0; i < num_classes; ++i) {
      for (int j = i + 1; j < num_classes; ++j, ++df) {
        cv::Mat alpha, svidx;
        Pair p;
        p.i = i;
        p.j = j;
        p.rho = svm->getDecisionFunction(df, alpha, svidx);
        for (int k = 0; k < static_cast<int>(svidx.total()); ++k) {
          p.sv.push_back(svidx.at<int>(k));
          p.alpha.push_back(alpha.at<double>(k));
        }
        pairs.push_back(std::move(p));
      }
    }
    auto model = std::make_shared<OpenCvModel>();
    model->svm = svm;
    num_classes_ = num_classes;
    gamma_ = options.gamma;
    support_ = std::move(support);
    pairs_ = std::move(pairs);
    opencv_ = std::move(model);
  } catch (const std::exception& e) {
    return InternalError(std::string("SVM: OpenCV threw: ") + e.what());
  }
  return Status::Ok();
}

std::vector<double> RbfSvmModel::Scores(const Eigen::VectorXd& x) const {
  PB_CHECK(trained()) << "RbfSvmModel used before Train";
  std::vector<double> scores(num_classes_, 0.0);
  if (num_classes_ == 1) return scores;
  PB_CHECK(x.size() == support_.cols()) << "vector of " << x.size() << ", trained on " << support_.cols();
  // Kernel values against every support vector once.
  const Eigen::VectorXd k = (-gamma_ * (support_.rowwise() - x.transpose()).rowwise().squaredNorm().array()).exp();
  std::vector<double> votes(num_classes_, 0.0), margin(num_classes_, 0.0);
  for (const Pair& p : pairs_) {
    double sum = -p.rho;
    for (size_t s = 0; s < p.sv.size(); ++s) sum += p.alpha[s] * k[p.sv[s]];
    votes[sum > 0 ? p.i : p.j] += 1.0;
    margin[p.i] += sum;
    margin[p.j] -= sum;
  }
  for (int c = 0; c < num_classes_; ++c) {
    scores[c] = votes[c] + 0.5 * std::tanh(margin[c] / double(num_classes_ - 1)) * 0.999;
  }
  return scores;
}

int RbfSvmModel::PredictWithOpenCv(const Eigen::VectorXd& x) const {
  PB_CHECK(trained()) << "RbfSvmModel used before Train";
  if (num_classes_ == 1) return 0;
  cv::Mat sample(1, static_cast<int>(x.size()), CV_32F);
  for (int b = 0; b < sample.cols; ++b) sample.at<float>(0, b) = static_cast<float>(x[b]);
  return static_cast<int>(std::lround(opencv_->svm->predict(sample)));
}

}  // namespace perceptbench::p15
