// The report of the "p04_edgelet_timing" family: its row schema, the read-off of one search within a budget, and the
// dispatch by mode to Fig. 10 (p04_timing_first_detection.cpp) or Figs. 6 and 8 with the clips' Figs. 9 and 11
// (p04_timing_budget.cpp, p04_timing_clips.cpp).
#include "experiments/families/p04_edgelets/p04_timing_report.h"

namespace perceptbench::experiments::p04 {

P04TimingRows::P04TimingRows()
    : focus(schema.Label("focus",
                         "the target (first_detection) or the frame's focus "
                         "object the library is built around")),
      library_key(schema.Label("library", "the library's objects, sorted, joined by '+'")),
      truth(schema.Label("truth", "the image's targets of the library's objects: 'label ignored;...'")),
      matches(schema.Label("matches",
                           "accepted matches in order: 'label truth "
                           "pairs_tried;...' (truth -1: false)")),
      clutter_share(schema.Value("clutter_share", "fraction", "Canny edge pixels off the targets / all (Fig. 11)")),
      shown_distractors(schema.Value("shown_distractors", "objects", "distractors rendered in the image")),
      library_objects(schema.Value("library_objects", "objects", "objects in the library")),
      library_views(schema.Value("library_views", "views", "training views in the library")),
      library_entries(schema.Value("library_entries", "entries", "library constellations over all kept paths")),
      library_mb(schema.Value("library_mb", "MB", "library payload (p04_timing.h, Footprint), 1e6 bytes")),
      frame(schema.Value("frame", "index", "clip frame (0 in first_detection)")),
      seed(schema.Value("seed", "index", "search seed index")),
      edgelets(schema.Value("edgelets", "edgelets", "edgelets of the image")),
      targets(schema.Value("targets", "objects", "scored targets of the library's objects in the image")),
      found(schema.Value("found", "0/1", "a correct detection was accepted (within the largest budget)")),
      pairs_to_first(schema.Value("pairs_to_first", "pairs", "pairs tried until the first correct detection")),
      pairs_tried(schema.Value("pairs_tried", "pairs", "pairs tried by the whole search")),
      budget_spent(schema.Value("budget_spent", "0/1", "the search ended on its budget")),
      wrong_before_first(
          schema.Value("wrong_before_first", "detections", "false detections before the first correct one")),
      edgelets_ms(schema.Timing("edgelets_ms", "line detector and edgelet cutting")),
      search_ms(schema.Timing("search_ms", "the search until it ended (budget, stop or every pair tried)")),
      search_to_first_ms(schema.Timing("search_to_first_ms", "search time until the first correct detection")),
      match_ms(schema.TimingFamily("match_ms.", "match_ms.<i>", "search time when match i was accepted")) {}

const P04TimingRows& TimingRows() {
  static const P04TimingRows kRows;
  return kRows;
}

using reports::ResultRow;

Result<WithinBudget> SearchWithin(const ResultRow& r, double budget_ms) {
  const P04TimingRows& f = TimingRows();
  WithinBudget out;
  PB_ASSIGN_OR_RETURN(out.truth, DecodeTruth(f.truth.Get(r)));
  PB_ASSIGN_OR_RETURN(std::vector<ScoredMatch> matches, DecodeMatches(f.matches.Get(r)));
  const double edgelets_ms = f.edgelets_ms.Get(r).value_or(0);
  out.hit.assign(out.truth.size(), false);
  for (size_t i = 0; i < matches.size(); ++i) {
    const std::optional<double> ms = f.match_ms.At(MatchTimeKey(i)).Get(r);
    if (!ms) return InvalidInput("row " + r.trial_id + ": no " + MatchTimeKey(i));
    if (edgelets_ms + *ms > budget_ms) break;  // accepted in order: the rest came later
    const ScoredMatch& m = matches[i];
    ++out.detections;
    if (m.truth < 0 || m.truth >= int(out.truth.size())) {
      ++out.false_detections;
      continue;
    }
    const bool ignored = out.truth[size_t(m.truth)].ignored;
    if (out.hit[size_t(m.truth)] && !ignored) ++out.false_detections;  // a second box on one target
    if (!ignored && !out.first_correct_ms) out.first_correct_ms = edgelets_ms + *ms;
    out.hit[size_t(m.truth)] = true;
  }
  return out;
}

Result<std::pair<bool, std::optional<double>>> FocusFound(const ResultRow& r, double budget_ms) {
  PB_ASSIGN_OR_RETURN(const WithinBudget w, SearchWithin(r, budget_ms));
  const std::string& focus = TimingRows().focus.Get(r);
  bool found = false;
  for (size_t t = 0; t < w.truth.size(); ++t) found |= w.hit[t] && !w.truth[t].ignored && w.truth[t].label == focus;
  return std::make_pair(found, w.first_correct_ms);
}

Status AggregateP04Timing(const std::vector<ResultRow>& rows, const P04TimingParams& p,
                          reports::ExperimentReport* report) {
  const kit::RowIndex index(rows);
  const kit::RowRefs ok = index.AllOk(p.method.label);
  if (p.mode == TimingMode::kFirstDetection) return AggregateFirstDetection(ok, p, report);
  return AggregateBudget(ok, p, report);
}

}  // namespace perceptbench::experiments::p04
