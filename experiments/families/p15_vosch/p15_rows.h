// Row columns and accuracy counting shared by the p15 classification families (Fig. 4, Tables II and
// III): each family declares these once in its own kit::RowSchema (ClassifiedFields) next to its own
// columns, records each classification through RecordOutcome and counts accuracy typed.
#pragma once

#include <string>

#include "experiments/families/kit/row_index.h"
#include "experiments/families/kit/row_schema.h"
#include "experiments/families/kit/trained_classifiers.h"
#include "reports/result_model.h"

namespace perceptbench::experiments::p15 {

/// The columns every p15 classification row holds.
struct ClassifiedFields {
  explicit ClassifiedFields(kit::RowSchema* schema);
  kit::LabelField truth;       // the true object id (class label)
  kit::LabelField descriptor;  // the paper's column of the method entry (GRSD2, C3-HLAC, ConVOSCH, VOSCH, ...)
  kit::LabelField classifier;  // the paper's row of the method entry (LSM, SVM, NN)
  kit::LabelField predicted;   // the top-ranked object id
  kit::ValueField correct;     // 1 when predicted == truth, else 0
  kit::ValueField points;      // points of the classified cloud
  kit::KeyedField<kit::TimingField> stage;  // "stage.<name>": the method's own stage times
};

/// Writes the method's stage times of `c` into `row`.
void RecordStages(const ClassifiedFields& f, const TimedClassification& c, reports::ResultRow* row);

/// Writes the outcome of `c` for a sample of class `truth`: its stage times, then `predicted` and
/// `correct` when it succeeded, else marks the row failed with the method's message. Returns c.ok().
bool RecordOutcome(const ClassifiedFields& f, const TimedClassification& c, const std::string& truth,
                   reports::ResultRow* row);

/// Correct rows among counted rows: failed rows count as wrong, skipped rows are not counted.
struct AccuracyCount {
  int n = 0;        // rows counted (ok + failed)
  int correct = 0;  // ok rows whose `correct` field is 1
  /// 100 * correct / n; NaN when n == 0.
  double Pct() const;
};

/// Counts the ok rows `ok` (correct where `correct` is 1) and the failed rows `failed`.
AccuracyCount CountCorrect(const kit::RowRefs& ok, const kit::RowRefs& failed, const kit::ValueField& correct);

/// The kit's claim (kit::ClaimHigherProportion) that `higher`'s accuracy is above `lower`'s, decided
/// by the 95 % interval of the difference of the two proportions of correct rows.
reports::Claim ClaimHigherAccuracy(const std::string& id, const std::string& statement, const std::string& higher_name,
                                   const AccuracyCount& higher, const std::string& lower_name,
                                   const AccuracyCount& lower);

/// `s` as a part of a snake_case claim id: lower case, any other character than [a-z0-9] as '_'.
std::string IdPart(const std::string& s);

/// `a` followed by `b`.
kit::RowRefs Concat(const kit::RowRefs& a, const kit::RowRefs& b);

/// The confusion matrix figure of `method` over all its scored rows (kit::CollectScored: failed rows in
/// the "(none)" column, skipped rows left out); classes in the order of `labels`.
Result<reports::ConfusionMatrixFigure> ConfusionOf(const std::string& id, const std::string& title,
                                                   const std::vector<std::string>& labels,
                                                   const std::vector<reports::ResultRow>& rows,
                                                   const std::string& method, const ClassifiedFields& f);

}  // namespace perceptbench::experiments::p15
