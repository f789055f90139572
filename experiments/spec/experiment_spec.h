// The common part of an experiment file (one YAML per reproduced table or figure). The task family
// reads its own keys (dataset, views, methods, protocol, ...) from `root` and the run then checks
// that no key was left unread.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "datasets/core/status.h"
#include "experiments/spec/config_node.h"

namespace perceptbench::experiments {

/// Why ours differs from the paper's number (issue 19's gap audit), an entry's optional `why:`
///   why: {kind: protocol, text: "the paper trains on ..."}
/// kind: bug_fixed (a bug of ours found and fixed), protocol (the paper's protocol differs from ours, stated),
/// stand_in (our stand-in data, with the measurement that shows it), open (not established: what is known).
struct GapWhy {
  std::string kind;  // one of kGapWhyKinds
  std::string text;  // one line
};
inline constexpr const char* kGapWhyKinds[] = {"bug_fixed", "protocol", "stand_in", "open"};

/// A number the paper prints (or a goal the issue sets), shown next to ours in the report.
struct PublishedValue {
  std::string quantity;          // e.g. "Table I / mug / recognition rate"
  std::optional<double> value;   // null where the paper gives none
  std::string unit;              // "%", "fraction" (a proportion in [0, 1]), "mm", "views/s"
  std::string metric;            // our metric name it compares to (summary.json), may be empty
  std::string note;
  std::optional<GapWhy> why;     // report only (paper.* is not in config_hash)
};

/// A curve the paper draws (a figure's points read off the paper), drawn dashed on our figure `figure`.
struct PublishedCurve {
  std::string name;    // legend entry, e.g. "paper Fig. 4 (no unit)"
  std::string figure;  // id of the line chart of this experiment that it belongs on
  std::vector<double> x, y;
  ConfigNode node;  // the entry, for errors found when the report is built (file:line:col)
};

/// One side of a claimed comparison of proportions: successes and sample size are metrics of ours.
struct ClaimSide {
  std::string name;              // "CVFH, N = 5"
  std::string successes_metric;  // e.g. "correct_count/cvfh_n5"
  std::string n_metric;          // e.g. "objects/cvfh_n5"
};

/// A claim of the paper that `higher`'s proportion exceeds `than`'s, checked on our metrics when the
/// report is built (experiments/families/kit/claims.h gives the verdict rule).
struct PaperClaim {
  std::string id;         // snake_case, unique in the file
  std::string statement;  // the paper's words and where it says so
  ClaimSide higher, than;
  ConfigNode node;        // the entry, for errors found when the report is built
};

/// One column of a table the paper prints (paper.tables): its numbers row by row.
struct PaperTableColumn {
  std::string key;             // what of ours the column compares to (p01: a method label); the family checks it
  std::string header;          // the paper's column header, e.g. "CVFH N=5"
  std::vector<double> values;  // one per row of the paper's table, in its order
  ConfigNode node;             // the column entry, for errors the family finds (file:line:col)
};

/// A table the paper prints, laid out next to ours by the family that reads it (e.g. p01 Table I,
/// objects recognised per scene). The family names the table ids it reads; any other id is an error.
struct PaperTable {
  std::string id;     // snake_case, unique in the file
  std::string title;  // "" = the family's default
  std::vector<PaperTableColumn> columns;
  ConfigNode node;    // the entry, for errors the family finds
};

/// The `head_to_head:` block: the methods of the file compared side by side on the same trials
/// (experiments/families/kit/head_to_head.h builds the comparison; experiments/head_to_head/README.md).
///   head_to_head:
///     correct: correct                     # row value, 1 = correct: accuracies, McNemar's exact test
///     errors: [rot_err_deg, trans_err_mm]  # row values, lower is better: Wilcoxon signed-rank test
///     class: category                      # row label for the per-class rows (optional)
///     methods: [cvfh_n10, vfh_n10]         # the row `method` names compared (optional: all, in row order)
/// At least one of `correct` and `errors`. The family's row schema must declare the fields (checked
/// when the experiment is planned).
struct HeadToHeadSpec {
  std::string correct;              // "" = correctness not compared
  std::vector<std::string> errors;
  std::string class_label;          // "" = no per-class rows
  std::vector<std::string> methods; // empty = every method of the rows
  ConfigNode node;                  // the block, for errors found when planning or reporting
};

/// The size an experiment file is run at (`perceptbench run --size`). Each is the file as written with
/// one override block merged over it:
///   kQuick    `quick:`   CI smoke: seconds per file; its numbers are not comparable with the paper's.
///   kDefault  `default:` what scripts/run.sh runs: numbers that mean something (enough samples for 95 %
///                        intervals of about +-10 points) within the suite's budget (<= 20 min on 2 cores);
///                        a file without a `default:` block runs as written.
///   kFull     none       the paper's sizes (nightly).
enum class RunSize { kQuick, kDefault, kFull };
const char* ToString(RunSize size);  // "quick", "default", "full"
/// "quick" | "default" | "full"; nullopt for anything else.
std::optional<RunSize> ParseRunSize(const std::string& text);
inline constexpr RunSize kAllRunSizes[] = {RunSize::kQuick, RunSize::kDefault, RunSize::kFull};

/// The smallest suite that runs a file (top-level `suite:`, default `default`; README "Three sizes"):
///   kDefault  the papers' own tables, figures and stated claims: `run --all` and scripts/run.sh,
///             each paper's files together within its share of the 20-minute budget.
///   kNightly  head-to-head examples, sanity checks and studies beyond the paper: only
///             `run --all --suite nightly` (scripts/nightly.sh), which runs every file.
enum class Suite { kDefault, kNightly };
const char* ToString(Suite suite);  // "default", "nightly"
/// "default" | "nightly"; nullopt for anything else.
std::optional<Suite> ParseSuite(const std::string& text);

struct ExperimentSpec {
  std::string file;       // path as given
  std::string id;         // snake_case, unique across experiments; output folder name
  std::string title;
  std::string citation;   // paper.citation
  std::string source;     // paper.source: "Table I", "Fig. 5"
  std::vector<PublishedValue> published;  // paper.published
  std::vector<PublishedCurve> published_curves;  // paper.curves
  std::vector<PaperClaim> claims;                // paper.claims
  std::vector<PaperTable> paper_tables;          // paper.tables
  std::optional<HeadToHeadSpec> head_to_head;    // head_to_head (report only: not in config_hash)
  std::string task;       // task family name (registry key)
  std::string stand_in_note;  // how our stand-in data differs from the paper's
  uint64_t seed = 1;      // experiment seed; every trial stream derives from (seed, trial id)
  int repeats = 1;        // timing repeats (timing metrics report the median over repeats)
  std::map<std::string, double> tolerances;  // metric -> absolute regression tolerance
  double timing_noise_ratio = 1.25;          // timings regress past this ratio of medians
  RunSize size = RunSize::kFull;  // which override block (if any) was merged over the file
  Suite suite = Suite::kDefault;  // suite: (report only: not in config_hash)
  // sha256 of the canonical (key-sorted JSON) resolved document + seed, without the report-only keys
  // (paper, title, stand_in_note, tolerances, timing_noise_ratio, head_to_head, suite): what the trials depend on.
  std::string config_hash;
  ConfigNode root;        // the resolved document, for the family's own keys
};

/// A table of numbers the paper prints, row major: nullopt where the paper leaves a cell empty.
using PublishedMatrix = std::vector<std::vector<std::optional<double>>>;

/// Reads a paper table a family's table spec carries (e.g. a printed confusion matrix): a list of
/// rows of numbers, `x` or null for a cell the paper leaves empty. `rows` / `cols` > 0 give the
/// expected shape; a wrong count is an error at the list or the row (file:line:col).
Result<PublishedMatrix> ReadPublishedMatrix(const ConfigNode& node, size_t rows, size_t cols);

/// Reads a mapping of names to numbers in [min, max] (a paper's per-class counts). A key that is not
/// in `names` is an error "unknown <what>; expected one of <names>" at that key.
Result<std::map<std::string, double>> ReadPublishedByName(const ConfigNode& node,
                                                          const std::vector<std::string>& names,
                                                          const std::string& what, double min, double max);

/// Loads and validates the common keys. `size` picks the override block (`quick:` or `default:`) merged
/// over the document; both blocks are checked whatever the size (each override must target an existing
/// key). `seed_override` replaces `seed`.
Result<ExperimentSpec> LoadExperimentSpec(const std::string& path, RunSize size,
                                          std::optional<uint64_t> seed_override = std::nullopt);

}  // namespace perceptbench::experiments
