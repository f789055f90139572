// Paper p04's timing protocols (Sec. IV-B, IV-C; Figs. 6, 8, 10): what a search under a per-frame budget found, the
// time and pairs until its first correct detection, the camera path of a clip, which objects a library of k objects
// holds, and the read-offs of the figures (the frame rate at which recall crosses 50 %, a ratio of mean times with its
// interval). Used by the p04_edgelet_timing family (p04_timing_family.cpp).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "datasets/core/camera.h"
#include "methods/p04_edgelets/p04_edgelets.h"

namespace perceptbench::experiments::p04 {

/// A target of one image: its label and visible box (pixels, continuous coordinates).
struct TruthBox {
  std::string label;
  ImageBox box;
};

/// One accepted match of a search, scored against the image's truth.
struct ScoredMatch {
  std::string label;
  std::optional<ImageBox> box;  // nullopt: the mapped outline misses the image
  int truth = -1;               // the truth box it hits (label equal, IoU >= threshold), -1: none
  int64_t pairs_tried = 0;      // FrameMatch::pairs_tried, search_ms
  double search_ms = 0;
};

/// What one timed search of one image found.
struct TimedSearch {
  std::vector<ScoredMatch> matches;  // in acceptance order
  ::perceptbench::p04::SearchStats stats;
  double edgelets_ms = 0, search_ms = 0;  // wall times of the two stages
  int edgelets = 0;
  int first_correct = -1;  // index into matches, -1: none
};

/// How a search is run: the budget (0: none) and whether it stops at its first correct detection.
struct TimedSearchSettings {
  double budget_ms = 0;   // per frame, the line detector's time included (Fig. 8: 1000 / f ms)
  int64_t max_pairs = 0;  // pairs tried per frame
  bool stop_at_first_correct = false;
  double iou_threshold = 0.5;  // PASCAL's
};

/// Extracts the image's edgelets, then searches them with `detector` (trained) under `settings`, each accepted match
/// scored against `truth`. A budget the line detector spends alone leaves the search none (a microsecond).
Result<TimedSearch> RunTimedSearch(const ::perceptbench::p04::EdgeletDetector& detector, const Sample& image,
                                   const std::vector<TruthBox>& truth, const TimedSearchSettings& settings,
                                   uint64_t seed);

/// A trained library's size: entries (n-tuples over all kept paths) and payload bytes: per entry its LibraryEntry (8 B)
/// and n int32 edgelet indices, 8 B per key and per prefix, 24 B per view edgelet (three doubles). Hash-table buckets
/// and node overhead are not counted (they depend on the standard library).
struct LibraryFootprint {
  int64_t entries = 0;
  double bytes = 0;
};
LibraryFootprint Footprint(const ::perceptbench::p04::EdgeletDetector& detector);

/// The rows' text columns: truth "label ignored;..." (ignored 0 / 1), matches "label truth pairs;..." in acceptance
/// order (truth -1: a false detection). Times and boxes are not kept: a row keeps each match's time in a timing column
/// of its own (MatchTimeKey), so the text is the same on every run.
std::string EncodeTruth(const std::vector<TruthBox>& truth, const std::vector<bool>& ignored);
std::string EncodeMatches(const std::vector<ScoredMatch>& matches);
struct TruthRecord {
  std::string label;
  bool ignored = false;
};
Result<std::vector<TruthRecord>> DecodeTruth(const std::string& text);
/// ScoredMatch without its box and time.
Result<std::vector<ScoredMatch>> DecodeMatches(const std::string& text);
/// The timing column of match i's search_ms: "match_ms.<i>" (three digits).
std::string MatchTimeKey(size_t i);

/// The objects of a library of `size` objects built around `focus` (Fig. 10: the target is always in it): `focus`, then
/// the other `objects` in their order. REQUIRES: focus in objects, 1 <= size <= objects.size().
std::vector<std::string> LibraryObjects(const std::vector<std::string>& objects, const std::string& focus, int size);

/// A clip's camera poses: T_world_cam0 turned about the vertical axis (world z) through `pivot` by angles spread evenly
/// over [-sweep_deg / 2, +sweep_deg / 2] (frame 0 at -sweep / 2; one frame: no turn), so the camera circles the table
/// at its height and tilt, looking past the pivot as camera 0 does.
std::vector<Pose> ClipCameraPoses(const Pose& T_world_cam0, const Eigen::Vector3d& pivot, int frames, double sweep_deg);

/// The highest frame rate at which `recall` (per frame rate, rates ascending) is >= `level`, linearly interpolated
/// between the grid rates where the curve crosses it downwards; nullopt when no rate reaches it.
std::optional<double> FrameRateAtRecall(const std::vector<double>& rates, const std::vector<double>& recall,
                                        double level);

/// mean_a / mean_b with a 95 % interval from the delta method on its logarithm (independent samples; sd the sample
/// standard deviations). nullopt when a mean is not positive or a side has fewer than 2 samples.
struct RatioEstimate {
  double ratio = 0, low = 0, high = 0;
};
std::optional<RatioEstimate> RatioOfMeans(double mean_a, double sd_a, size_t n_a, double mean_b, double sd_b,
                                          size_t n_b);

}  // namespace perceptbench::experiments::p04
