// p04 recall diagnostics: where the detector loses an instance whose place in a test image is known (one
// of its training views mapped into the image by a known affine). The stages, each a subset of the one
// before it where the comment says "of those":
//   view_edgelets     edgelets of the view
//   twins             of those, the ones whose mapped centre has a test edgelet within twin_px with an
//                     orientation within twin_rad of the mapped one (the test edgelet is its twin)
//   constellations    the view's library entries over every kept path
//   all_twins         of those, entries whose n edgelets all have twins
//   on_path           of those, entries whose twins' chain follows the path as the search's wedges test it
//   same_key          of those, entries whose key is among the keys the search looks up for the twins' chain
//   crowded           of those, entries whose keys hold more entries than are verified (max_entries_per_key)
// and, on the instance (test edgelets that are twins):
//   instance_pairs    pairs meeting theta0 (every kept path) with both edgelets on it: what a search without
//                     a budget would start from on the instance
// and from the search itself (SearchTrace):
//   pairs_tried       pairs the search tried (the whole image)
//   pairs_on_instance of those, pairs whose two edgelets are on the instance
//   prefix_3/_4       of those, chains that reached 3 / 4 edgelets, all on the instance
//   full_on_instance  of those, full matches with every edgelet on the instance
//   verified_right    verified candidates of the instance's label whose mapped view box overlaps the true
//                     box by IoU >= 0.5 (any chain)
//   accepted_right    of those, the ones with E < alpha
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "methods/p04_edgelets/p04_edgelets.h"

namespace perceptbench::p04 {

struct RecallStages {
  int64_t view_edgelets = 0, twins = 0;
  int64_t constellations = 0, all_twins = 0, on_path = 0, same_key = 0, crowded = 0;
  int64_t instance_pairs = 0, pairs_tried = 0, pairs_on_instance = 0, prefix_3 = 0, prefix_4 = 0, full_on_instance = 0;
  int64_t verified_right = 0, accepted_right = 0;
  RecallStages& operator+=(const RecallStages& o);
};

/// The instance: the view (an index into EdgeletDetector::Views()) and the affine taking its pixels to
/// the test image's.
struct InstanceTruth {
  int view = 0;
  Affine H;
};

/// Counts the stages above for one instance; `trace` is the detector's search on `test`
/// (SearchEdgelets with a trace; one search serves every instance of the image).
/// REQUIRES: detector trained, truth.view a valid index.
RecallStages MeasureRecallStages(const EdgeletDetector& detector, const std::vector<Edgelet>& test,
                                 const InstanceTruth& truth, const SearchTrace& trace, double twin_px = 2,
                                 double twin_rad = 0.1);

/// The names of the stages, in the order above, and their values.
std::vector<std::pair<std::string, int64_t>> StageValues(const RecallStages& s);

/// One line "view_edgelets=... twins=... ..." in the order above.
std::string FormatStages(const RecallStages& s);

}  // namespace perceptbench::p04
