// p15 LSM from moments (lsm_moments.h): a leave-one-out fold trained from the full set's moments minus
// its held-out views' against the LSM computed from the fold's scaled rows by definition, and the
// moments store's reuse rules.
#include "methods/p15_vosch/lsm_moments.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <random>

#include "datasets/core/rng.h"
#include "methods/p15_vosch/subspace_models.h"

namespace perceptbench::p15 {
namespace {

constexpr int kMomentsDims = 24, kMomentsClasses = 5, kMomentsViews = 6, kRowsPerView = 9;

// Rows of view v of class c: an offset of 3 (so the bin minima are far from 0 and the centring terms
// count), class c's own 4-dimensional subspace with positive weights, and noise in every bin.
std::vector<std::vector<float>> ViewRows(int c, int v) {
  Rng rng(StreamSeed(7, "lsm_moments_view", std::to_string(c) + "/" + std::to_string(v)));
  std::uniform_real_distribution<double> w(0.1, 1.0), noise(0.0, 0.05);
  std::vector<std::vector<float>> out;
  for (int r = 0; r < kRowsPerView; ++r) {
    std::vector<float> x(kMomentsDims);
    for (auto& e : x) e = static_cast<float>(3.0 + noise(rng));
    for (int k = 0; k < 4; ++k) x[(4 * c + k) % kMomentsDims] += static_cast<float>(w(rng) * (1 + k));
    out.push_back(std::move(x));
  }
  return out;
}

// The rows of every view but `held_out` (-1: all views), and their classes.
void FoldRows(int held_out, std::vector<std::vector<float>>* rows, std::vector<int>* classes) {
  for (int v = 0; v < kMomentsViews; ++v) {
    if (v == held_out) continue;
    for (int c = 0; c < kMomentsClasses; ++c) {
      for (auto& r : ViewRows(c, v)) {
        rows->push_back(std::move(r));
        classes->push_back(c);
      }
    }
  }
}

// The top-k eigenvectors of a symmetric matrix with eigenvalues above cut x the largest.
Eigen::MatrixXd Top(const Eigen::MatrixXd& m, int k, double cut) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(m);
  const int n = static_cast<int>(m.rows());
  int kept = 0;
  while (kept < k && kept < n && solver.eigenvalues()[n - 1 - kept] > cut * solver.eigenvalues()[n - 1]) ++kept;
  return solver.eigenvectors().rightCols(kept).rowwise().reverse();
}

// The LSM by its definition on scaled rows (Sec. V-A): PCA of all scaled rows, then each class's
// autocorrelation in the PCA space; similarities of `query` to each class.
std::vector<double> DefinitionSimilarities(const std::vector<std::vector<float>>& rows, const std::vector<int>& classes,
                                           const MinMaxScaler& scaler, int d, int c, double cut,
                                           const Eigen::VectorXd& query) {
  Eigen::MatrixXd all = Eigen::MatrixXd::Zero(kMomentsDims, kMomentsDims);
  for (const auto& r : rows) {
    const Eigen::VectorXd x = scaler.Apply(r);
    all += x * x.transpose();
  }
  const Eigen::MatrixXd w = Top(all / double(rows.size()), d, cut);
  std::vector<double> sims;
  const Eigen::VectorXd z = w.transpose() * query;
  for (int k = 0; k < kMomentsClasses; ++k) {
    Eigen::MatrixXd r = Eigen::MatrixXd::Zero(w.cols(), w.cols());
    int n = 0;
    for (size_t i = 0; i < rows.size(); ++i) {
      if (classes[i] != k) continue;
      const Eigen::VectorXd zi = w.transpose() * scaler.Apply(rows[i]);
      r += zi * zi.transpose();
      ++n;
    }
    const Eigen::MatrixXd p = Top(r / n, c, cut);
    sims.push_back((p.transpose() * z).norm() / z.norm());
  }
  return sims;
}

int Argmax(const std::vector<double>& v) { return int(std::max_element(v.begin(), v.end()) - v.begin()); }

TEST(P15LsmMomentsTest, FoldFromFullMomentsMinusHeldOutMatchesTheDefinition) {
  std::vector<std::vector<float>> all_rows;
  std::vector<int> all_classes;
  FoldRows(-1, &all_rows, &all_classes);
  const LsmClassMoments full = LsmClassMoments::Of(all_rows, all_classes, kMomentsClasses, kMomentsDims);
  const double cut = EigenvalueCutForFloatInput(kMomentsDims, std::ldexp(1.0, -24));
  int compared = 0, wrong = 0;
  for (int held_out = 0; held_out < kMomentsViews; ++held_out) {
    std::vector<std::vector<float>> rows, held;
    std::vector<int> classes, held_classes;
    FoldRows(held_out, &rows, &classes);
    for (int c = 0; c < kMomentsClasses; ++c) {
      for (auto& r : ViewRows(c, held_out)) {
        held.push_back(std::move(r));
        held_classes.push_back(c);
      }
    }
    LsmClassMoments fold = full;
    fold.Subtract(LsmClassMoments::Of(held, held_classes, kMomentsClasses, kMomentsDims, &full.origin));
    MinMaxScaler scaler;
    scaler.Fit(rows);
    for (int d : {0, 12}) {
      for (int c : {2, 4, 8}) {
        LinearSubspaceModel lsm;
        ASSERT_TRUE(lsm.TrainFromMoments(fold, scaler, d, c, cut).ok());
        for (size_t q = 0; q < held.size(); ++q) {
          const Eigen::VectorXd x = scaler.Apply(held[q]);
          const std::vector<double> got = lsm.Similarities(x);
          const std::vector<double> want =
              DefinitionSimilarities(rows, classes, scaler, d == 0 ? kMomentsDims : d, c, cut, x);
          for (int k = 0; k < kMomentsClasses; ++k) EXPECT_NEAR(got[k], want[k], 1e-9) << "class " << k;
          EXPECT_EQ(Argmax(got), Argmax(want));
          wrong += Argmax(got) != held_classes[q];
          ++compared;
        }
      }
    }
  }
  EXPECT_EQ(compared, kMomentsViews * 2 * 3 * kMomentsClasses * kRowsPerView);
  // The held-out rows are classified (mostly) right: the comparison is between working classifiers.
  EXPECT_LT(wrong, compared / 10);
}

// Views "<label>/<v>" of the five classes, their rows, and one store.
class P15LsmStoreTest : public ::testing::Test {
 protected:
  P15LsmStoreTest() {
    for (int v = 0; v < kMomentsViews; ++v) {
      for (int c = 0; c < kMomentsClasses; ++c) {
        LabeledSample s;
        s.sample.id = labels_[c] + "/" + std::to_string(v);
        s.label = labels_[c];
        rows_of_view_[s.sample.id] = ViewRows(c, v);
        training_.push_back(s);
        view_classes_.push_back(c);
      }
    }
  }
  // The moments of a set's rows about `origin` (null: the rows' minima).
  LsmClassMoments MomentsOf(const std::vector<LabeledSample>& set, const std::vector<int>& classes,
                            const Eigen::VectorXd* origin) const {
    std::vector<std::vector<float>> rows;
    std::vector<int> row_classes;
    for (size_t k = 0; k < set.size(); ++k) {
      for (const auto& r : rows_of_view_.at(set[k].sample.id)) {
        rows.push_back(r);
        row_classes.push_back(classes[k]);
      }
    }
    return LsmClassMoments::Of(rows, row_classes, kMomentsClasses, kMomentsDims, origin);
  }
  // store_.Moments of a set, counting direct accumulations in accumulated_.
  Result<std::shared_ptr<const LsmClassMoments>> Moments(const std::string& key, const std::vector<LabeledSample>& set,
                                                         const std::vector<int>& classes,
                                                         const std::vector<std::string>& labels) {
    return store_.Moments(
        key, set, classes, labels,
        [&] {
          ++accumulated_;
          return MomentsOf(set, classes, nullptr);
        },
        [this](const Sample& s) -> Result<std::vector<std::vector<float>>> { return rows_of_view_.at(s.id); });
  }
  // Every view but view 2.
  void Fold(std::vector<LabeledSample>* fold, std::vector<int>* classes) const {
    for (size_t k = 0; k < training_.size(); ++k) {
      if (training_[k].sample.id.back() == '2') continue;
      fold->push_back(training_[k]);
      classes->push_back(view_classes_[k]);
    }
  }

  const std::vector<std::string> labels_ = {"a", "b", "c", "d", "e"};
  std::vector<LabeledSample> training_;
  std::vector<int> view_classes_;
  std::map<std::string, std::vector<std::vector<float>>> rows_of_view_;
  LsmMomentsStore store_;
  int accumulated_ = 0;
};

TEST_F(P15LsmStoreTest, SubtractsLackingViewsFromItsReferenceOnly) {
  const auto full = Moments("rows", training_, view_classes_, labels_);
  ASSERT_TRUE(full.ok());
  EXPECT_EQ(accumulated_, 1);
  // The same set again: the reference itself.
  const auto again = Moments("rows", training_, view_classes_, labels_);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again.value().get(), full.value().get());
  EXPECT_EQ(accumulated_, 1);
  // A fold (view 2 held out): subtracted, equal to its direct moments (about the reference's origin,
  // the subtracted moments' own) up to rounding.
  std::vector<LabeledSample> fold;
  std::vector<int> fold_classes;
  Fold(&fold, &fold_classes);
  const auto sub = Moments("rows", fold, fold_classes, labels_);
  ASSERT_TRUE(sub.ok());
  EXPECT_EQ(accumulated_, 1) << "subtracted, not accumulated";
  const LsmClassMoments direct = MomentsOf(fold, fold_classes, &full.value()->origin);
  for (int c = 0; c < kMomentsClasses; ++c) {
    EXPECT_EQ(sub.value()->count[c], direct.count[c]);
    EXPECT_LT((sub.value()->outer[c] - direct.outer[c]).norm(), 1e-10 * direct.outer[c].norm());
    EXPECT_LT((sub.value()->sum[c] - direct.sum[c]).norm(), 1e-10 * direct.sum[c].norm());
  }
  // Not a subset (a view the reference lacks), other labels, another rows key: accumulated directly.
  std::vector<LabeledSample> other = fold;
  other.push_back({});
  other.back().sample.id = "a/new";
  other.back().label = "a";
  rows_of_view_["a/new"] = ViewRows(0, 9);
  std::vector<int> other_classes = fold_classes;
  other_classes.push_back(0);
  ASSERT_TRUE(Moments("rows", other, other_classes, labels_).ok());
  EXPECT_EQ(accumulated_, 2);
  ASSERT_TRUE(Moments("rows", fold, fold_classes, {"a", "b", "c", "d", "z"}).ok());
  EXPECT_EQ(accumulated_, 3);
  ASSERT_TRUE(Moments("other rows", fold, fold_classes, labels_).ok());
  EXPECT_EQ(accumulated_, 4) << "a new rows key: its first set becomes its reference";
}

TEST_F(P15LsmStoreTest, KeepsBasesOfItsReferenceMomentsOnly) {
  const auto full = Moments("rows", training_, view_classes_, labels_);
  std::vector<LabeledSample> fold;
  std::vector<int> fold_classes;
  Fold(&fold, &fold_classes);
  const auto sub = Moments("rows", fold, fold_classes, labels_);
  ASSERT_TRUE(full.ok() && sub.ok());
  std::vector<std::vector<float>> all_rows;
  std::vector<int> all_classes;
  FoldRows(-1, &all_rows, &all_classes);
  MinMaxScaler scaler;
  scaler.Fit(all_rows);
  int bases = 0;
  const auto basis = [&](const std::shared_ptr<const LsmClassMoments>& m, int d) {
    return store_.Basis(m, scaler.min(), scaler.inv_range(), d, 1e-9, [&, d] {
      ++bases;
      return LinearSubspaceModel::ComputeBasis(*m, scaler, d, 1e-9);
    });
  };
  for (int d : {8, 8, 12}) ASSERT_TRUE(basis(full.value(), d).ok());
  EXPECT_EQ(bases, 2) << "d = 8 once, d = 12 once";
  for (int k = 0; k < 2; ++k) ASSERT_TRUE(basis(sub.value(), 8).ok());
  EXPECT_EQ(bases, 4) << "a subtracted set's basis is not kept";
  const auto kept = basis(full.value(), 12);
  ASSERT_TRUE(kept.ok());
  EXPECT_EQ(bases, 4);
  // A model of dimension c from the kept basis is the one TrainFromMoments gives.
  for (int c : {2, 8}) {
    LinearSubspaceModel from_basis, from_moments;
    from_basis.TrainFromBasis(*kept.value(), c);
    ASSERT_TRUE(from_moments.TrainFromMoments(*full.value(), scaler, 12, c, 1e-9).ok());
    EXPECT_EQ(from_basis.subspace_dims(), from_moments.subspace_dims());
    const Eigen::VectorXd x = scaler.Apply(all_rows[7]);
    EXPECT_EQ(from_basis.Similarities(x), from_moments.Similarities(x));
  }
}

TEST_F(P15LsmStoreTest, KeepsReferencesWithinItsByteBound) {
  // Room for two references: of five rows keys (thresholds differing per fold), the first two are kept.
  const size_t one = ApproxBytes(MomentsOf(training_, view_classes_, nullptr));
  LsmMomentsStore store(2 * one + one / 2);
  int accumulated = 0;
  const auto moments = [&](const std::string& key, const std::vector<LabeledSample>& set,
                           const std::vector<int>& classes) {
    return store.Moments(
        key, set, classes, labels_,
        [&] {
          ++accumulated;
          return MomentsOf(set, classes, nullptr);
        },
        [this](const Sample& s) -> Result<std::vector<std::vector<float>>> { return rows_of_view_.at(s.id); });
  };
  std::vector<LabeledSample> fold;
  std::vector<int> fold_classes;
  Fold(&fold, &fold_classes);
  for (int key = 0; key < 5; ++key) {
    ASSERT_TRUE(moments("rows " + std::to_string(key), training_, view_classes_).ok());
  }
  EXPECT_EQ(accumulated, 5);
  LsmMomentsStore::Stats stats = store.stats();
  EXPECT_EQ(stats.references, 2);
  EXPECT_EQ(stats.not_kept, 3);
  EXPECT_EQ(stats.reference_bytes, 2 * one);
  EXPECT_LE(stats.reference_bytes, 2 * one + one / 2);
  EXPECT_EQ(ApproxBytes(store), sizeof(LsmMomentsStore) + 2 * one);
  // A kept key subtracts; a key over the bound accumulates its fold directly, the same moments as
  // the direct ones.
  const auto kept = moments("rows 0", fold, fold_classes);
  const auto over = moments("rows 4", fold, fold_classes);
  ASSERT_TRUE(kept.ok() && over.ok());
  EXPECT_EQ(accumulated, 6);
  stats = store.stats();
  EXPECT_EQ(stats.subtracted, 1);
  EXPECT_EQ(stats.accumulated, 1);
  EXPECT_EQ(stats.references, 2);
  const LsmClassMoments direct = MomentsOf(fold, fold_classes, nullptr);
  for (int c = 0; c < kMomentsClasses; ++c) {
    EXPECT_EQ(over.value()->outer[c], direct.outer[c]);
    EXPECT_LT((kept.value()->outer[c] - MomentsOf(fold, fold_classes, &kept.value()->origin).outer[c]).norm(),
              1e-10 * direct.outer[c].norm());
  }
}

}  // namespace
}  // namespace perceptbench::p15
