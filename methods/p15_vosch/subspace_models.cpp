#include "methods/p15_vosch/subspace_models.h"

#include <Eigen/Eigenvalues>
#include <pcl/ml/svm.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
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
/// eigenvalue is <= relative_cut x the largest (or <= 0).
Eigen::MatrixXd TopEigenvectors(const Eigen::MatrixXd& sym, int k, double relative_cut) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(sym);
  const Eigen::VectorXd& values = solver.eigenvalues();  // ascending
  const int n = static_cast<int>(values.size());
  const double largest = n > 0 ? values[n - 1] : 0.0;
  std::vector<int> keep;
  for (int i = n - 1; i >= 0 && static_cast<int>(keep.size()) < k; --i) {
    if (!(values[i] > relative_cut * largest) || !(values[i] > 0.0)) break;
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

double EigenvalueCutForFloatInput(int bins, double unit_roundoff) {
  PB_CHECK(bins >= 1 && unit_roundoff >= 0.0) << "bins " << bins << ", unit roundoff " << unit_roundoff;
  return 2.0 * unit_roundoff * std::sqrt(double(bins));
}

Status LinearSubspaceModel::Train(const std::vector<std::vector<float>>& vectors, const std::vector<int>& classes,
                                  int num_classes, const MinMaxScaler& scaler, int pca_dims, int subspace_dims,
                                  double relative_eigenvalue_cut) {
  PB_RETURN_IF_ERROR(CheckTrainingSet(vectors, classes, num_classes, "LSM"));
  const LsmClassMoments moments =
      LsmClassMoments::Of(vectors, classes, num_classes, static_cast<int>(vectors.front().size()));
  return TrainFromMoments(moments, scaler, pca_dims, subspace_dims, relative_eigenvalue_cut);
}

namespace {

// D (S - s m^T - m s^T + n m m^T) D with m the scaler's minima relative to the moments' origin: the
// sum of outer products of the scaled vectors D (x - m).
Eigen::MatrixXd ScaledOuter(const Eigen::MatrixXd& outer, const Eigen::VectorXd& sum, double count,
                            const Eigen::VectorXd& m, const MinMaxScaler& scaler) {
  Eigen::MatrixXd r = outer - sum * m.transpose() - m * sum.transpose() + count * m * m.transpose();
  return scaler.inv_range().asDiagonal() * r * scaler.inv_range().asDiagonal();
}

}  // namespace

Status LinearSubspaceModel::TrainFromMoments(const LsmClassMoments& moments, const MinMaxScaler& scaler,
                                             int pca_dims, int subspace_dims, double relative_eigenvalue_cut) {
  PB_CHECK(subspace_dims >= 1) << "subspace_dims " << subspace_dims;
  PB_ASSIGN_OR_RETURN(const LsmBasis basis, ComputeBasis(moments, scaler, pca_dims, relative_eigenvalue_cut));
  TrainFromBasis(basis, subspace_dims);
  return Status::Ok();
}

Result<LsmBasis> LinearSubspaceModel::ComputeBasis(const LsmClassMoments& moments, const MinMaxScaler& scaler,
                                                   int pca_dims, double relative_eigenvalue_cut) {
  PB_CHECK(pca_dims >= 0) << "pca_dims " << pca_dims;
  PB_CHECK(relative_eigenvalue_cut >= 0.0 && relative_eigenvalue_cut < 1.0) << "cut " << relative_eigenvalue_cut;
  const int num_classes = moments.num_classes(), input_dims = moments.dims();
  PB_CHECK(num_classes >= 1 && scaler.dims() == input_dims) << "scaler of " << scaler.dims() << ", moments of " << input_dims;
  for (int c = 0; c < num_classes; ++c) {
    if (!(moments.count[c] >= 0.5)) return InvalidInput("LSM: class " + std::to_string(c) + " has no vectors");
  }
  LsmBasis basis;
  basis.compress = pca_dims > 0 && pca_dims < input_dims;
  const int d = basis.compress ? pca_dims : input_dims;
  const Eigen::VectorXd m = scaler.min() - moments.origin;  // the scaling's minima about the origin

  // ---- PCA over every training vector: the autocorrelation of all classes' scaled vectors ----
  if (basis.compress) {
    Eigen::MatrixXd outer = Eigen::MatrixXd::Zero(input_dims, input_dims);
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(input_dims);
    double count = 0.0;
    for (int c = 0; c < num_classes; ++c) {
      outer += moments.outer[c];
      sum += moments.sum[c];
      count += moments.count[c];
    }
    basis.projection = TopEigenvectors(ScaledOuter(outer, sum, count, m, scaler) / count, d, relative_eigenvalue_cut);
    if (basis.projection.cols() == 0) return InvalidInput("LSM: the training vectors are all zero");
  } else {
    basis.projection = Eigen::MatrixXd::Identity(input_dims, input_dims);
  }
  const int used_d = static_cast<int>(basis.projection.cols());

  // ---- per-class subspaces: R_i = W^T D (S_i - s_i m^T - m s_i^T + N_i m m^T) D W / N_i ----
  // (S_i, s_i about the origin, m relative to it); every eigenvector above the cut
  const Eigen::MatrixXd u = scaler.inv_range().asDiagonal() * basis.projection;  // U = D W
  const Eigen::VectorXd g = u.transpose() * m;                                   // U^T m
  basis.class_vectors.resize(num_classes);
  for (int c = 0; c < num_classes; ++c) {
    const Eigen::MatrixXd su = moments.outer[c].selfadjointView<Eigen::Lower>() * u;
    const Eigen::VectorXd a = u.transpose() * moments.sum[c];
    Eigen::MatrixXd r = u.transpose() * su;
    r -= a * g.transpose() + g * a.transpose();
    r += moments.count[c] * g * g.transpose();
    r = (0.5 / moments.count[c]) * (r + r.transpose());  // exactly symmetric
    basis.class_vectors[c] = TopEigenvectors(r, used_d, relative_eigenvalue_cut);
  }
  return basis;
}

void LinearSubspaceModel::TrainFromBasis(const LsmBasis& basis, int subspace_dims) {
  PB_CHECK(subspace_dims >= 1 && !basis.class_vectors.empty()) << "subspace_dims " << subspace_dims;
  const int num_classes = static_cast<int>(basis.class_vectors.size());
  const int used_d = static_cast<int>(basis.projection.cols());
  compress_ = basis.compress;
  projection_ = basis.projection;
  int total = 0;
  class_dims_.assign(num_classes, 0);
  class_offset_.assign(num_classes, 0);
  for (int c = 0; c < num_classes; ++c) {
    class_offset_[c] = total;
    class_dims_[c] = std::min(subspace_dims, static_cast<int>(basis.class_vectors[c].cols()));
    total += class_dims_[c];
  }
  stacked_.resize(total, used_d);
  for (int c = 0; c < num_classes; ++c) {
    if (class_dims_[c] > 0) {
      stacked_.middleRows(class_offset_[c], class_dims_[c]) = basis.class_vectors[c].leftCols(class_dims_[c]).transpose();
    }
  }
  num_classes_ = num_classes;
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

namespace {

// LIBSVM reports through one global print function; each training thread collects its own output.
thread_local std::string* libsvm_output = nullptr;
void CollectLibsvmOutput(const char* text) {
  if (libsvm_output != nullptr) *libsvm_output += text;
}

// The per-problem "optimization finished, #iter = N" lines of svm_train (and cap warnings, which
// LIBSVM 3.11 does not have: it iterates until the tolerance is met).
RbfSvmModel::TrainingStats ParseLibsvmOutput(const std::string& text, int rows) {
  RbfSvmModel::TrainingStats stats;
  const std::string iter = "#iter = ", cap = "reaching max number of iterations";
  for (size_t at = text.find(iter); at != std::string::npos; at = text.find(iter, at + 1)) {
    const long long n = std::stoll(text.substr(at + iter.size()));
    stats.binary_problems += 1;
    stats.total_iterations += n;
    stats.max_iterations = std::max(stats.max_iterations, n);
  }
  for (size_t at = text.find(cap); at != std::string::npos; at = text.find(cap, at + 1)) stats.capped_problems += 1;
  (void)rows;
  return stats;
}

}  // namespace

// The trained LIBSVM model with its own copy of the support vectors (svm_train points model->SV into
// the training problem, which does not outlive Train).
struct RbfSvmModel::LibsvmModel {
  svm_model* model = nullptr;
  std::vector<svm_node> nodes;  // every support vector, index -1 terminated
  ~LibsvmModel() {
    if (model != nullptr) svm_free_and_destroy_model(&model);
  }
};

namespace {

std::vector<svm_node> SparseNodes(const Eigen::VectorXd& x) {
  std::vector<svm_node> out;
  for (int b = 0; b < x.size(); ++b) {
    if (x[b] != 0.0) out.push_back({b + 1, x[b]});
  }
  out.push_back({-1, 0.0});
  return out;
}

svm_parameter LibsvmParameter(const RbfSvmModel::Options& options) {
  svm_parameter p{};
  p.svm_type = C_SVC;
  p.kernel_type = RBF;
  p.degree = 3;
  p.gamma = options.gamma;
  p.coef0 = 0.0;
  p.cache_size = options.cache_mb;
  p.eps = options.tolerance;
  p.C = options.cost;
  p.nr_weight = 0;
  p.nu = 0.5;
  p.p = 0.1;
  p.shrinking = options.shrinking ? 1 : 0;
  p.probability = 0;
  return p;
}

}  // namespace

Status RbfSvmModel::Train(const std::vector<std::vector<float>>& vectors, const std::vector<int>& classes,
                          int num_classes, const MinMaxScaler& scaler, const Options& options) {
  PB_RETURN_IF_ERROR(CheckTrainingSet(vectors, classes, num_classes, "SVM"));
  const int dims = static_cast<int>(vectors.front().size());
  num_classes_ = 0;
  gamma_ = options.gamma;
  stats_ = {};
  pairs_.clear();
  libsvm_.reset();
  if (num_classes == 1) {
    support_.resize(0, dims);
    num_classes_ = 1;
    return Status::Ok();
  }
  // The problem: sparse rows of the scaled vectors, labels = class indices.
  std::vector<std::vector<svm_node>> rows(vectors.size());
  std::vector<svm_node*> row_ptrs(vectors.size());
  std::vector<double> labels(vectors.size());
  for (size_t k = 0; k < vectors.size(); ++k) {
    rows[k] = SparseNodes(scaler.Apply(vectors[k]));
    row_ptrs[k] = rows[k].data();
    labels[k] = classes[k];
  }
  svm_problem problem{static_cast<int>(vectors.size()), labels.data(), row_ptrs.data()};
  const svm_parameter param = LibsvmParameter(options);
  if (const char* error = svm_check_parameter(&problem, &param)) return InvalidInput(std::string("SVM: ") + error);
  static std::once_flag print_once;
  std::call_once(print_once, [] { svm_set_print_string_function(&CollectLibsvmOutput); });
  std::string output;
  libsvm_output = &output;
  svm_model* model = svm_train(&problem, &param);
  libsvm_output = nullptr;
  auto owned = std::make_shared<LibsvmModel>();
  owned->model = model;
  stats_ = ParseLibsvmOutput(output, static_cast<int>(vectors.size()));
  ExtractModel(dims, owned.get());
  num_classes_ = num_classes;
  libsvm_ = std::move(owned);
  return Status::Ok();
}

// Copies the support vectors (dense, for Scores, and as nodes the model points to) and the pairwise
// decision functions, each stored with i < j (LIBSVM orders classes by first appearance; a pair in the
// other order is negated: the decision value for (j, i) is minus that for (i, j)).
void RbfSvmModel::ExtractModel(int dims, LibsvmModel* owned) {
  svm_model* m = owned->model;
  const int total = m->l, nr = m->nr_class;
  support_ = Eigen::MatrixXd::Zero(total, dims);
  for (int r = 0; r < total; ++r) {
    for (const svm_node* n = m->SV[r]; n->index != -1; ++n) support_(r, n->index - 1) = n->value;
  }
  for (int r = 0; r < total; ++r) {
    for (const svm_node* n = m->SV[r]; n->index != -1; ++n) owned->nodes.push_back(*n);
    owned->nodes.push_back({-1, 0.0});
  }
  for (int r = 0, at = 0; r < total; ++r) {
    m->SV[r] = owned->nodes.data() + at;
    while (owned->nodes[at].index != -1) ++at;
    ++at;
  }
  std::vector<int> start(nr, 0);
  for (int c = 1; c < nr; ++c) start[c] = start[c - 1] + m->nSV[c - 1];
  for (int a = 0, p = 0; a < nr; ++a) {
    for (int b = a + 1; b < nr; ++b, ++p) {
      Pair pair;
      const bool swap = m->label[a] > m->label[b];
      const double sign = swap ? -1.0 : 1.0;
      pair.i = swap ? m->label[b] : m->label[a];
      pair.j = swap ? m->label[a] : m->label[b];
      pair.rho = sign * m->rho[p];
      for (int k = 0; k < m->nSV[a]; ++k) {
        pair.sv.push_back(start[a] + k);
        pair.alpha.push_back(sign * m->sv_coef[b - 1][start[a] + k]);
      }
      for (int k = 0; k < m->nSV[b]; ++k) {
        pair.sv.push_back(start[b] + k);
        pair.alpha.push_back(sign * m->sv_coef[a][start[b] + k]);
      }
      pairs_.push_back(std::move(pair));
    }
  }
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

int RbfSvmModel::PredictWithLibsvm(const Eigen::VectorXd& x) const {
  PB_CHECK(trained()) << "RbfSvmModel used before Train";
  if (num_classes_ == 1) return 0;
  const std::vector<svm_node> nodes = SparseNodes(x);
  return static_cast<int>(std::lround(svm_predict(libsvm_->model, nodes.data())));
}

}  // namespace perceptbench::p15
