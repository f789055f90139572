// Each paper's claims gathered over its experiments: the `pNN_claims` table of the paper issues. One row
// per claim of every experiment of an output root whose id starts with the paper's key ("p05_fig6" ->
// "p05"), with the experiment, its size, the claim's statement, verdict, the evidence in words, and the
// deciding value with its interval. Written as <out_root>/claims/<paper>_claims.csv beside index.html
// (which shows the same rows per paper), so a reader sees every claim of a paper on one page.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "reports/result_model.h"

namespace perceptbench::reports {

/// The paper an experiment belongs to: its id up to the first '_' ("p01_table1" -> "p01").
std::string PaperKeyOf(const std::string& experiment_id);

/// The claims table of every paper with at least one claim, by paper key. Rows are sorted by experiment
/// id, then in the experiment's own claim order. Table id "<paper>_claims"; columns: experiment, size,
/// claim, statement, verdict, evidence, deciding_value, interval_low, interval_high, unit (numbers in
/// FormatNumber's precision; empty where the claim has none).
std::map<std::string, Table> PaperClaimTables(const std::vector<ExperimentReport>& reports);

/// Writes <out_root>/claims/<paper>_claims.csv for each table of PaperClaimTables (atomic per file), and
/// removes <paper>_claims.csv files of papers that no longer have claims in the output root.
Status WritePaperClaimTables(const std::string& out_root, const std::vector<ExperimentReport>& reports);

}  // namespace perceptbench::reports
