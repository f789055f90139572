// Confusion-matrix figures over typed rows: truth and prediction are row labels; a row that failed or
// predicts nothing lands in a last "(none)" column, so failures show as misses.
#pragma once

#include <string>
#include <vector>

#include "experiments/families/kit/row_index.h"
#include "reports/result_model.h"

namespace perceptbench::experiments::kit {

/// Figure `id` over `rows` (ok and failed rows of one method, e.g. RowIndex::Ok + FailedRows): rows are
/// the true label, columns the predicted one, in the order of `labels` plus a last "(none)" row and
/// column. A row counts once: at (truth, predicted) when it is ok and holds `predicted`, at (truth,
/// "(none)") otherwise; a label outside `labels` counts as "(none)"; rows without `truth` are left out.
reports::ConfusionMatrixFigure ConfusionFigure(const std::string& id, const std::string& title,
                                               const std::vector<std::string>& labels, const RowRefs& rows,
                                               const LabelField& truth, const LabelField& predicted);

}  // namespace perceptbench::experiments::kit
