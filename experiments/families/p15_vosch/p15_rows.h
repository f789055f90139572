// Row columns and accuracy counting shared by the p15 classification families (Fig. 4, Tables II and
// III): each family declares the kit's classification columns (kit::ClassifiedFields with
// ClassifiedOptions) and the method entry's columns (EntryFields) in its own kit::RowSchema next to
// its own columns, records each classification through kit::RecordOutcome and counts accuracy typed.
#pragma once

#include <string>

#include "experiments/families/kit/classified_fields.h"
#include "experiments/families/kit/row_index.h"
#include "experiments/families/kit/row_schema.h"
#include "experiments/families/p15_vosch/p15_common.h"
#include "reports/result_model.h"

namespace perceptbench::experiments::p15 {

/// The kit's classification columns as p15 describes them: truth and predicted are object ids.
/// `classify`: declare the "classify" timing (false where a row holds several classifications).
kit::ClassifiedFieldsOptions ClassifiedOptions(bool classify);

/// The paper's layout coordinates of a row's method entry.
struct EntryFields {
  explicit EntryFields(kit::RowSchema* schema);
  /// Writes `entry`'s descriptor and classifier into `row`.
  void Set(const MethodEntry& entry, reports::ResultRow* row) const;
  kit::LabelField descriptor;  // the paper's column of the method entry (GRSD2, C3-HLAC, ConVOSCH, VOSCH, ...)
  kit::LabelField classifier;  // the paper's row of the method entry (LSM, SVM, NN)
};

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
                                                   const std::string& method, const kit::ClassifiedFields& f);

}  // namespace perceptbench::experiments::p15
