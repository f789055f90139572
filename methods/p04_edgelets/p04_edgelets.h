// p04_edgelets: detection of texture-minimal objects by edgelet constellations over fixed paths (the
// edgelet-constellation paper, p04; Sec. III). Training views are the labelled images (one view of
// one object each); Detect returns one box per accepted match: the matched view's outline (view_box)
// mapped through the refined affine, score -E (Eq. 3, so higher is better), template_id = the view's
// sample id. Detections of one label overlapping a better one by IoU > nms_iou are dropped.
// Depth (Sec. IV-D, depth_regions.h): DetectInRegions searches each given region (depth background
// subtraction's boxes) on its own and gives each detection a pose when the image and the matched view have
// depth; Detect gives none.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "datasets/core/status.h"
#include "methods/api/object_detector_2d.h"
#include "methods/p04_edgelets/depth_regions.h"
#include "methods/p04_edgelets/library.h"
#include "methods/p04_edgelets/search.h"

namespace perceptbench::p04 {

/// The view outline a detection's box is mapped from.
enum class ViewBox { kImage, kForeground, kSegments };
inline std::array<std::pair<ViewBox, const char*>, 3> EnumNames(ViewBox) {
  return {{{ViewBox::kImage, "image"}, {ViewBox::kForeground, "foreground"}, {ViewBox::kSegments, "segments"}}};
}

struct EdgeletDetectorParams {
  // The paper's segments are LSD's (ref. [16]; `lsd`). Default `fld`: LSD's a-contrario validation
  // depends on the image size, so a view cropped to its object box and the same object in a larger
  // test image give different segments (80 x 60 artwork pasted into 320 x 240, the detection
  // conformance data: 72 of 109 view edgelets over the 3 views have a scene twin within 0.5 px with
  // LSD, 119 of 126 with FLD's local Canny + line fit).
  LineDetector line_detector = LineDetector::kFld;
  double edgelet_px = 10;      // edgelet length, px (Sec. IV)
  // Shortest segment cut into edgelets, px. Not given: half an edgelet, so every piece is 5-10 px.
  double min_edgelet_px = 5;
  // edgelets.h: where a segment's edgelets sit. Default kEqual (the paper's cut). kDyadic keeps 82-100 %
  // of a view's edgelets as twins at scales 0.75-1.4 against 43 % for kEqual (recall_stages on a drawn
  // shape, p04_edgelets_test), but halves the edgelets and with them the constellations: on p04 validation
  // images (fig7's set-up, seed 1001, 8 images, 786 views) it found no target at eps 0.02-0.06.
  CutMode cut = CutMode::kEqual;
  int n = 5;                   // edgelets per constellation (Sec. IV, "preliminary tests"); 4..6
  // Path angle tolerance, radians (Sec. IV: "0.02"; the unit is not printed). Read as 0.02 rad, a view of
  // p04_fig7's procedural tools (20-100 edgelets) holds ~0.1 constellation of a kept path, and the twins
  // of a view constellation in a test image follow the path within 0.02 rad in none of 124 cases (0.5-1 px
  // noise over 20-50 px steps; recall_stages). Validation (fig7's set-up on seed 1001, 16 images, 20 views
  // per object; criterion: mean detection rate at 1 FPPI over the objects): 0.02 rad 0.017, 0.0628
  // (0.02 pi, the paper's value read in units of the orientation range pi) 0.183-0.256 (bin_margin and
  // view effects varied). p04_fig7 runs eps 0.0628; the default stays the printed value read as radians.
  double eps = 0.02;
  // The tolerance of the test-time wedges, radians; 0 means eps (the paper uses one eps for both).
  // A wider search wedge admits test edgelets displaced along their lines (cut positions follow the
  // segments' end points, which move by 1-2 px between a view and a test image).
  double search_eps = 0;
  int paths_drawn = 100;       // random paths ranked (Sec. III-C)
  int paths_kept = 6;          // best paths kept (Sec. III-C, "up to 6")
  // Quantisation of the key (not given): phi in bins of pi/18 (10 deg, about 4x the orientation noise
  // of LSD on 10-px pieces) and log(delta) in bins of 0.15 (a 16 % length ratio step).
  double phi_bin_rad = M_PI / 18;
  double log_delta_bin = 0.15;
  // Soft bins at test time (KeyCodec::ExtendSoft): a value within bin_margin bins of its bin's edge also
  // looks up the neighbouring bin. Not in the paper; 0 is its hard quantisation (the default). The bins
  // split 34 % of the view constellations whose twins follow the path (drawn shape, scale 1, search_eps
  // 0.06). Validation as for eps (at eps 0.0628): margin 0.25 0.256 vs 0 0.192 (clean views), 0.167 vs
  // 0.183 (views with the camera effects), search 1.4-2x slower; p04_fig7 runs 0.25 with clean views.
  double bin_margin = 0;
  // Shortest vector between consecutive constellation edgelets, px. Not given: one edgelet length;
  // closer centres are neighbouring pieces of one line, whose direction (0.5 px noise over < 10 px)
  // is far less certain than eps.
  double min_step_px = 10;
  // Constellations stored per (path, view). Not given: caps dense views (parallel lines) so one view
  // cannot dominate the ranking of paths or the library.
  int max_per_view = 2000;
  // Seed of the random paths (training draws from Rng(StreamSeed(path_seed, name, "paths"))).
  int path_seed = 0;
  StepChoice step_choice = StepChoice::kNearestInLibrary;
  // ICE (Eqs. 1-2), not given: lambda 10 px/rad weighs a 0.1 rad turn like 1 px; beta 8 px, under one
  // edgelet length, so a correspondence never jumps to the next piece of a line; 10 refits.
  double lambda_px_per_rad = 10;
  double beta_px = 8;
  int ice_steps = 10;
  CostRatio cost_ratio = CostRatio::kDistinctOverMatched;  // Eq. 3 as printed
  // Acceptance E < alpha (not given): half the cost of an unexplained view edgelet (beta / 2), so
  // with ~1.5 px residuals at least ~60 % of the view's edgelets are explained.
  double alpha = 4;
  // Library entries verified per full match (not given): bins holding more are ambiguous structure;
  // an even stride over the bin is verified.
  int max_entries_per_key = 32;
  // Which entries are verified when a match's keys hold more (search.h): an even stride, or the best
  // fits of the 5-point affine. Not validated yet: the stride, as before the choice existed.
  VerifyOrder verify_order = VerifyOrder::kStride;
  // Plausible view-to-image maps (not given): views at one distance against test objects at 0.5-1.2 m
  // stay within scale 0.3-3; a singular-value ratio over 2 is a degenerate fit, not foreshortening
  // between neighbouring hemisphere views.
  double min_scale = 0.3;
  double max_scale = 3.0;
  double max_anisotropy = 2.0;
  bool greedy_removal = true;  // Sec. III-D: explained edgelets leave further searches
  // Per-frame budgets: pairs tried (deterministic) and milliseconds (machine-bound, Figs. 6, 8); 0 is
  // no limit. The default pair budget is a deterministic cap on one frame's work.
  int max_pairs = 20000;
  double time_budget_ms = 0;
  // What a view's detection box is: the whole training image (default: the detection family's
  // contract, as for template matching, is that a training image spans its object's box), the convex
  // hull of its foreground (for views rendered on a plain background, uncropped), or its segments'
  // end points (the edgelets' extent).
  ViewBox view_box = ViewBox::kImage;
  // Foreground of view_box = foreground: pixels whose grey level differs from the median of the
  // view's border by more than fg_grey_levels (5 sigma of the stand-in's strongest RGB noise, sigma
  // 5), after a 3x3 opening. No such pixel: the segment end points.
  double fg_grey_levels = 25;
  double nms_iou = 0.5;  // PASCAL's overlap: two boxes of one label that would match one truth
  // Depth of an edgelet for the pose (DetectInRegions; depth_regions.h NearestDepth): the nearest return within
  // this many pixels of its centre. Not given: 1 (a 3 x 3 window): an edgelet on a silhouette lies on a depth
  // edge, and the object's side of an occluding edge is the near one.
  int depth_window_px = 1;

  Status Validate() const;
  LibrarySettings Library() const;
  SearchSettings Search() const;
  template <class F>
  void VisitFields(F&& f) {
    f("line_detector", line_detector);
    f("edgelet_px", edgelet_px);
    f("min_edgelet_px", min_edgelet_px);
    f("cut", cut);
    f("n", n);
    f("eps", eps);
    f("search_eps", search_eps);
    f("paths_drawn", paths_drawn);
    f("paths_kept", paths_kept);
    f("phi_bin_rad", phi_bin_rad);
    f("log_delta_bin", log_delta_bin);
    f("bin_margin", bin_margin);
    f("min_step_px", min_step_px);
    f("max_per_view", max_per_view);
    f("path_seed", path_seed);
    f("step_choice", step_choice);
    f("lambda_px_per_rad", lambda_px_per_rad);
    f("beta_px", beta_px);
    f("ice_steps", ice_steps);
    f("cost_ratio", cost_ratio);
    f("alpha", alpha);
    f("max_entries_per_key", max_entries_per_key);
    f("verify_order", verify_order);
    f("min_scale", min_scale);
    f("max_scale", max_scale);
    f("max_anisotropy", max_anisotropy);
    f("greedy_removal", greedy_removal);
    f("max_pairs", max_pairs);
    f("time_budget_ms", time_budget_ms);
    f("view_box", view_box);
    f("fg_grey_levels", fg_grey_levels);
    f("nms_iou", nms_iou);
    f("depth_window_px", depth_window_px);
  }
};

class EdgeletDetector final : public ObjectDetector2d {
 public:
  static constexpr const char* kName = "p04_edgelets";

  static Result<std::unique_ptr<ObjectDetector2d>> Create(const nlohmann::json& params);
  /// REQUIRES: params.Validate().ok() (checked).
  explicit EdgeletDetector(const EdgeletDetectorParams& params);

  std::string Name() const override { return kName; }
  nlohmann::json ParamsJson() const override;
  /// Views without edgelets are skipped (counted in SkippedViews()); none usable, or no constellation
  /// on any drawn path, is an error.
  Status Train(const std::vector<LabeledSample>& views) override;
  /// Stages: edgelets, search, boxes. Random draws from Rng(StreamSeed(image.seed, name, "search")).
  DetectionResult Detect(const Sample& image) const override;
  /// Sec. IV-D: the image's edgelets, then one search per region of `regions` over the edgelets whose centre
  /// lies in it (seeded by the image's seed and the region's index), boxes and NMS as in Detect. A detection's
  /// T_cam_obj is depth_regions.h's PoseFromMatch: the matched view's camera frame (the frame of its segmented
  /// cloud, the view's depth) into the image's camera, when the image has depth and intrinsics and the view
  /// had depth and intrinsics; else none. Stages: edgelets, search, boxes.
  DetectionResult DetectInRegions(const Sample& image, const std::vector<ImageBox>& regions) const;

  /// The search itself with its counters (for benchmarks and tests); REQUIRES: trained. `trace` as in
  /// SearchFrame.
  SearchOutcome SearchEdgelets(const std::vector<Edgelet>& edgelets, uint64_t seed, SearchTrace* trace = nullptr) const;

  /// Per-call budgets and stop rule in place of the params' (the time-budget experiments, Figs. 6, 8, 10).
  struct SearchControl {
    int64_t max_pairs = 0;       // 0: no limit
    double time_budget_ms = 0;   // 0: no limit
    std::function<bool(const FrameMatch&)> stop_after;  // SearchSettings::stop_after
  };
  /// SearchEdgelets under `control`; the same random draws as without it. REQUIRES: trained.
  SearchOutcome SearchEdgelets(const std::vector<Edgelet>& edgelets, uint64_t seed, const SearchControl& control,
                               SearchTrace* trace = nullptr) const;
  /// The first stage of Detect: the image's edgelets.
  Result<std::vector<Edgelet>> ImageEdgelets(const Sample& image) const;
  /// The edgelets of an 8-bit grey image as Train and Detect extract them.
  Result<std::vector<Edgelet>> Edgelets(const cv::Mat& grey) const;
  /// The box Detect reports for `match` in a width x height image: the matched view's outline through
  /// match.H, clipped to the image; nullopt when nothing of it is inside.
  std::optional<ImageBox> MatchBox(const FrameMatch& match, int width, int height) const;
  /// The label of the view `match` found.
  const std::string& MatchLabel(const FrameMatch& match) const { return views_[size_t(match.view)].label; }
  /// Rank counts shared with other detectors of the same params (library.h RankCountCache): a training
  /// over views another one ranked reuses their counts; the library is the same as without.
  void ShareRankCounts(std::shared_ptr<RankCountCache> cache) { rank_counts_ = std::move(cache); }
  const EdgeletDetectorParams& Params() const { return params_; }
  const std::vector<PathLibrary>& Libraries() const { return libraries_; }
  const std::vector<ViewModel>& Views() const { return views_; }
  int SkippedViews() const { return skipped_views_; }

 private:
  // SearchFrame with `settings` and the image's seeded stream.
  SearchOutcome RunSearch(const std::vector<Edgelet>& edgelets, uint64_t seed, const SearchSettings& settings,
                          SearchTrace* trace) const;
  // The image's edgelets and size (stage "edgelets"); false with result->status set when the image is unusable or
  // the detector untrained.
  bool FrameEdgelets(const Sample& image, DetectionResult* result, std::vector<Edgelet>* edgelets,
                     cv::Size* size) const;
  // One detection per match with a box inside the image (edgelets: those the matches index), with its pose
  // when `pose` (DetectInRegions); appended to *all.
  void AddDetections(const SearchOutcome& outcome, const std::vector<Edgelet>& edgelets, const Sample& image,
                     int width, int height, bool pose, std::vector<Detection2d>* all) const;
  // Sorted by score, then NMS per label (nms_iou), into result->detections.
  void Suppress(std::vector<Detection2d> all, DetectionResult* result) const;
  EdgeletDetectorParams params_;
  std::vector<ViewModel> views_;
  std::vector<std::optional<ViewDepth>> view_depth_;  // per view: its cloud's centroid and edgelet depths
  std::vector<PathLibrary> libraries_;
  int skipped_views_ = 0;
  std::shared_ptr<RankCountCache> rank_counts_;  // nullptr: rank every view
};

}  // namespace perceptbench::p04
