// Regression compare: every metric of a baseline run against a new run (`perceptbench compare BASE NEW`,
// scripts/nightly.sh). Verdict rules (ecosystem.md 4.2; issue "Regression compare"):
//  * accuracy-type metrics (is_timing == false) are deterministic given the seed: they regress when they
//    move past the metric's absolute `tolerance` in the bad direction (a move past it in the good
//    direction is "improved"). Tolerance and direction come from the BASELINE (the baseline is the
//    contract a change is held to); a changed tolerance/direction is noted on the row.
//  * timings (is_timing == true) compare by the ratio of medians over repeats (new / base, median of
//    `repeats`, or `value` when there are none). They regress when the ratio exceeds
//    CompareOptions::timing_noise_ratio AND the absolute increase exceeds timing_min_delta_ms; with at
//    least timing_utest_min_repeats repeats on both sides, a two-sided Mann-Whitney U test must also
//    reject "same distribution" at timing_utest_alpha (compare.py / benchstat practice).
//  * "missing": in the baseline, not in the new run (a regression unless !missing_is_regression);
//    "new": only in the new run (never a regression).
//  * an experiment of the new run that has no baseline at all is "without a baseline"
//    (CompareResult::no_baseline): nothing of it was compared, so FormatCompareTable and the HTML list
//    it in a section of its own. A baseline of another run size (quick / default / full) is compared
//    but noted (CompareResult::size_note): its numbers are not expected to agree.
// Exit-code policy is the caller's: `perceptbench compare` exits 1 when HasRegression() or when an
// experiment has no baseline (unless --allow-no-baseline), else 0.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "reports/result_model.h"

namespace perceptbench::reports {

enum class Verdict { kOk, kImproved, kRegressed, kMissing, kNew };
const char* ToString(Verdict v);  // "ok", "improved", "regressed", "missing", "new"

struct CompareOptions {
  // New/base ratio of timing medians above which a timing regresses (below 1/ratio: improved).
  // 1.25 = 25%: run-to-run noise of a shared 2-core box, between casbin's 110% alert and
  // github-action-benchmark's 200% default (ecosystem.md 4.2). Must be > 1.
  double timing_noise_ratio = 1.25;
  // A timing never regresses (or improves) by less than this absolute change of the median, in ms:
  // sub-millisecond stages are dominated by scheduler noise.
  double timing_min_delta_ms = 0.5;
  // With >= this many repeats on both sides, also require a Mann-Whitney U test (two-sided, normal
  // approximation with tie correction) to reject at `timing_utest_alpha`. compare.py needs >= 9.
  int timing_utest_min_repeats = 9;
  double timing_utest_alpha = 0.05;
  // Compare timings at all (false: timings are reported with verdict ok and a note).
  bool compare_timings = true;
  // A metric of the baseline absent from the new run counts as a regression.
  bool missing_is_regression = true;
  // Accuracy moves smaller than relative_epsilon * max(1, |base|) are float noise, never verdicts.
  double relative_epsilon = 1e-9;

  Status Validate() const;  // names the bad field
};

struct MetricComparison {
  std::string name;
  bool is_timing = false;
  Direction direction = Direction::kHigherIsBetter;
  double tolerance = 0.0;           // the baseline's (accuracy metrics)
  std::optional<double> base;       // value (accuracy) or median of repeats (timing)
  std::optional<double> next;
  std::optional<double> delta;      // next - base
  std::optional<double> ratio;      // timings: next / base
  std::optional<double> p_value;    // timings with enough repeats: Mann-Whitney U two-sided p
  Verdict verdict = Verdict::kOk;
  std::string note;                 // why, in a few words
};

/// A changed provenance entry (flattened key, e.g. "git.commit").
struct ProvenanceChange {
  std::string key;
  std::optional<std::string> base, next;  // absent on one side
};

struct CompareResult {
  std::string experiment_id;
  std::vector<MetricComparison> metrics;  // baseline order, then metrics new in `next`
  std::vector<ProvenanceChange> provenance_changes;
  // Non-empty when the two sides read different data (reports/data_compare.h): one line saying how.
  std::string data_note;
  // The new run has this experiment and the baseline does not: every metric is "new".
  bool no_baseline = false;
  // Non-empty when both sides ran at different sizes: "base size full, new size default".
  std::string size_note;
  bool missing_is_regression = true;  // copied from CompareOptions
  /// Any "regressed" metric, or any "missing" one when missing_is_regression.
  bool HasRegression() const;
  int Count(Verdict v) const;
};

/// Compares one experiment's metrics. Precondition: options.Validate().ok().
CompareResult Compare(const ExperimentReport& base, const ExperimentReport& next, const CompareOptions& options = {});

/// Matches experiments by id: one CompareResult per id in either list (sorted by id). An experiment
/// only in `base` has all its metrics "missing"; one only in `next` has all "new".
std::vector<CompareResult> CompareAll(const std::vector<ExperimentReport>& base,
                                      const std::vector<ExperimentReport>& next, const CompareOptions& options = {});

bool HasRegression(const std::vector<CompareResult>& results);

/// Ids of the experiments of the new run without a baseline (CompareResult::no_baseline), sorted.
std::vector<std::string> ExperimentsWithoutBaseline(const std::vector<CompareResult>& results);

/// Two-sided p-value of the Mann-Whitney U test for samples a and b (normal approximation with tie
/// correction and continuity correction); 1 when either sample is empty or all values tie.
double MannWhitneyUPValue(const std::vector<double>& a, const std::vector<double>& b);

/// Plain-text table (one line per metric, regressions first within each experiment), one line
/// "<experiment>: <data_note>" per experiment whose sides read different data or ran at different
/// sizes, a section "NO BASELINE: K experiments ..." listing one id per line when some experiment has
/// no baseline, and a closing summary line "compare: N regressed, N improved, N ok, N missing, N new"
/// (followed by ", K experiments without a baseline" when K > 0).
std::string FormatCompareTable(const std::vector<CompareResult>& results);
/// Self-contained compare.html (regressions first, provenance changes listed).
std::string RenderCompareHtml(const std::vector<CompareResult>& results, const std::string& base_label,
                              const std::string& next_label);
Status WriteCompareHtml(const std::string& path, const std::vector<CompareResult>& results,
                        const std::string& base_label, const std::string& next_label);

}  // namespace perceptbench::reports
