// Head-to-head: the methods of one experiment side by side on identical trials, for any family on
// the kit. The experiment file's `head_to_head:` block (HeadToHeadSpec) names the per-trial
// correctness field, error fields and class label of the family's rows; the report then gets an
// accuracy (Wilson 95 % interval) and median errors per method, per-class rows, and for every pair
// of methods McNemar's exact test on correctness and the Wilcoxon signed-rank test on each error
// (experiments/evaluators/paired_tests.h), Holm-adjusted over the pairs of each quantity.
//
// Pairing: a trial takes part when every compared method has a row for it (ok or failed; skipped
// rows do not count). For correctness a failed row, or an ok row without the field, counts as wrong;
// an error pairs the trials where both methods have a finite value. The class of a trial is the
// label of its first method's row.
#pragma once

#include <vector>

#include "datasets/core/status.h"
#include "experiments/families/kit/row_schema.h"
#include "experiments/spec/experiment_spec.h"
#include "reports/result_model.h"

namespace perceptbench::experiments::kit {

/// Holm-adjusted p-values below this favour the better method of a pair (PairedTest::favours): the
/// conventional 5 % family-wise level, the same level as the 95 % intervals of the claims.
inline constexpr double kHeadToHeadAlpha = 0.05;

/// When the experiment is planned: the block's fields are declared by `schema` (`correct` and
/// `errors` as values, `class` as a label), else an error at the block naming the declared ones. A
/// family without a schema cannot be compared.
Status CheckHeadToHeadFields(const HeadToHeadSpec& spec, const RowSchema* schema);

/// The comparison over `rows` (plan order). Errors at the block: a listed method without rows, fewer
/// than two methods. `schema` gives the error fields' units (may be nullptr: no units).
Result<reports::HeadToHead> BuildHeadToHead(const HeadToHeadSpec& spec, const std::vector<reports::ResultRow>& rows,
                                            const RowSchema* schema);

/// tables/head_to_head_methods.csv, head_to_head_classes.csv (with a class field) and
/// head_to_head_tests.csv, at full precision (FormatNumber); absent values are empty cells.
std::vector<reports::Table> HeadToHeadTables(const reports::HeadToHead& h);

}  // namespace perceptbench::experiments::kit
