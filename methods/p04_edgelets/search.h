// p04 detection in clutter (Sec. III-D): per fixed path, test edgelet pairs meeting theta0 +- eps in
// seeded random order, each grown one edgelet a step along the path while its quantised prefix is in
// the library; a full match is verified against every library entry of its key (least-squares affine,
// ICE, Eq. 3) and the best entry is accepted when E < alpha, its explained test edgelets then removed
// from further searches (greedy; optional). The search stops when every pair was tried or a budget
// (pairs tried, milliseconds) is spent.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "datasets/core/rng.h"
#include "methods/p04_edgelets/ice.h"
#include "methods/p04_edgelets/library.h"

namespace perceptbench::p04 {

/// One training view as the search uses it.
struct ViewModel {
  std::string label, id;
  std::vector<Edgelet> edgelets;
  /// Points whose image under a detection's affine bounds its box (the view's object outline).
  std::vector<std::array<double, 2>> outline;
};

/// Which wedge candidate extends the chain (Fig. 4b: "one is selected"; the rule is not given).
enum class StepChoice { kNearest, kNearestInLibrary };
inline std::array<std::pair<StepChoice, const char*>, 2> EnumNames(StepChoice) {
  return {{{StepChoice::kNearest, "nearest"}, {StepChoice::kNearestInLibrary, "nearest_in_library"}}};
}

/// Which library entries of a full match's keys are verified when they are more than the cap.
enum class VerifyOrder { kStride, kFit };
inline std::array<std::pair<VerifyOrder, const char*>, 2> EnumNames(VerifyOrder) {
  return {{{VerifyOrder::kStride, "stride"}, {VerifyOrder::kFit, "fit"}}};
}

struct FrameMatch;

/// What the search needs from the detector's params (p04_edgelets.h documents each value).
struct SearchSettings {
  double eps = 0.02;
  double min_step_px = 10;
  double phi_bin_rad = M_PI / 18;
  double log_delta_bin = 0.15;
  double bin_margin = 0;  // soft bins: KeyCodec::ExtendSoft's margin, a fraction of a bin
  StepChoice step_choice = StepChoice::kNearestInLibrary;
  IceSettings ice;
  double alpha = 4;
  int max_entries_per_key = 32;
  VerifyOrder verify_order = VerifyOrder::kStride;
  double min_scale = 0.3, max_scale = 3.0;
  double max_anisotropy = 2.0;
  bool greedy_removal = true;
  int64_t max_pairs = 0;        // 0: no limit
  double time_budget_ms = 0;    // 0: no limit
  // Called on every accepted match, in acceptance order; true stops the search there (time to the first
  // correct detection, Fig. 10). Empty: the search runs to its end or budget.
  std::function<bool(const FrameMatch&)> stop_after;
};

/// One accepted detection.
struct FrameMatch {
  int view = 0;
  Affine H;                    // view pixels -> test pixels, after ICE
  double cost = 0;             // Eq. 3
  std::vector<int> explained;  // distinct test edgelets matched under H
  std::vector<int> matched_view;  // the view edgelets with a match under H (the pose's depth, depth_regions.h)
  // The search's counters when the match was accepted: pairs tried and wall time since the search began.
  int64_t pairs_tried = 0;
  double search_ms = 0;
};

struct SearchStats {
  int64_t pairs_tried = 0;
  int64_t full_matches = 0;  // chains of n edgelets whose key is in the library
  int64_t verified = 0;      // library entries verified by ICE
  int64_t extensions = 0;    // edgelets appended to chains after their first pair
  int64_t prefix_stops = 0;  // chains ended because no candidate kept a library prefix
  bool budget_spent = false;
  bool stopped = false;      // SearchSettings::stop_after ended the search
};

/// What one search did, for diagnostics (SearchFrame's optional output).
struct TriedPair {
  int path = 0;
  std::vector<int> tuple;  // the test edgelets tried: the pair, then each appended edgelet
  int accepted = 0;        // leading edgelets of tuple whose prefix (the whole tuple: key) is in the library
};
struct VerifiedCandidate {
  int path = 0, view = 0;
  Affine H;         // after ICE
  double cost = 0;  // Eq. 3
};
struct SearchTrace {
  std::vector<TriedPair> pairs;
  std::vector<VerifiedCandidate> candidates;  // every plausible verified library entry
};

struct SearchOutcome {
  std::vector<FrameMatch> matches;  // in acceptance order
  SearchStats stats;
};

/// Searches `test` (the image's edgelets) for the views of `libraries`. The paths take turns: each
/// round tries the next start edgelet of every path's own shuffled order, its theta0 partners in
/// shuffled order (so a budget cut leaves every path a share, and the pairs of each path are visited in
/// random order as in the paper). Random draws from `rng` only.
/// `trace`, when not null, receives every tried pair and verified candidate.
SearchOutcome SearchFrame(const std::vector<Edgelet>& test, const std::vector<PathLibrary>& libraries,
                          const std::vector<ViewModel>& views, const SearchSettings& settings, Rng& rng,
                          SearchTrace* trace = nullptr);

/// The keys the search looks up for the chain `tuple` of test edgelets (2..n of them; soft bins with
/// settings.bin_margin), prefixes kept only while in `lib` (the last step: keys in lib.table). Empty
/// when some prefix is not in the library.
std::vector<uint64_t> ChainKeys(const std::vector<Edgelet>& test, const std::vector<int>& tuple, const PathLibrary& lib,
                                const KeyCodec& codec, double bin_margin);

/// True when the chain `tuple` (n test edgelets) follows `path` as the search's wedges test it: its first
/// pair meets theta0 within eps either way, each later edgelet lies in the wedge of its turn, every step at
/// least min_step_px.
bool FollowsPath(const std::vector<Edgelet>& test, const std::vector<int>& tuple, const FixedPath& path, double eps,
                 double min_step_px);

/// The test edgelets j (not in `skip`, at least min_step_px away) whose direction from `from` lies
/// within eps of `direction` (both_ways: or of direction + pi), nearest first (ties by index).
std::vector<int> WedgeCandidates(const std::vector<Edgelet>& test, int from, double direction, double eps,
                                 double min_step_px, bool both_ways, const std::vector<char>& skip);

/// WedgeCandidates over a grid of the test edgelets, for the many wedge queries of one search: the same lists
/// (same edgelets, same order), from the edgelets of the grid cells that the wedge's cone can reach. The cone is
/// walked in steps of one cell along its ray; each step's trapezoid is covered by its bounding box of cells, so
/// every edgelet within the wedge is in a visited cell and then passes WedgeCandidates' own test.
class WedgeIndex {
 public:
  /// REQUIRES: cell_px > 0.
  WedgeIndex(const std::vector<Edgelet>& test, double cell_px);
  /// WedgeCandidates(test, from, direction, eps, min_step_px, both_ways, skip) for the grid's `test`.
  /// REQUIRES: eps < pi / 2.
  std::vector<int> Candidates(int from, double direction, double eps, double min_step_px, bool both_ways,
                              const std::vector<char>& skip) const;

 private:
  // Marks the cells the cone from `o` along (rx, ry) can reach (one side) in visited_ with stamp_.
  void MarkCone(const Edgelet& o, double rx, double ry, double tan_eps) const;
  const std::vector<Edgelet>& test_;
  double cell_px_;
  double x0_ = 0, y0_ = 0, x1_ = 0, y1_ = 0;  // the edgelets' bounding box
  int cols_ = 0, rows_ = 0;
  std::vector<int> cell_start_;  // CSR: the edgelets of cell c are items_[cell_start_[c] .. cell_start_[c + 1])
  std::vector<int> items_;
  mutable std::vector<unsigned> visited_;  // per cell: the stamp of the last query that reached it
  mutable unsigned stamp_ = 0;
  mutable std::vector<int> cells_;  // the cells of the current query
};

}  // namespace perceptbench::p04
