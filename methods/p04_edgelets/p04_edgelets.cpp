#include "methods/p04_edgelets/p04_edgelets.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <exception>
#include <nlohmann/json.hpp>
#include <tuple>
#include <utility>

#include "datasets/core/check.h"
#include "datasets/core/param_checks.h"
#include "datasets/core/params_codec.h"
#include "datasets/core/rng.h"
#include "methods/baselines/opencv_images/image_input.h"

namespace perceptbench::p04 {

Status EdgeletDetectorParams::Validate() const {
  PB_RETURN_IF_ERROR(params::RequireInRange("edgelet_px", edgelet_px, 1.0, 1000.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("min_edgelet_px", min_edgelet_px, 1.0, edgelet_px));
  PB_RETURN_IF_ERROR(params::RequireInRange("n", n, 4, KeyCodec::kMaxEdgelets));
  if (!(eps > 0)) return params::FieldError("eps", "must be > 0 radians, got " + params::FormatNumber(eps));
  PB_RETURN_IF_ERROR(params::RequireInRange("eps", eps, 0.0, M_PI / 4));
  PB_RETURN_IF_ERROR(params::RequireInRange("search_eps", search_eps, 0.0, M_PI / 4));
  PB_RETURN_IF_ERROR(params::RequireInRange("paths_drawn", paths_drawn, 1, 100000));
  if (paths_kept > paths_drawn) {
    return params::FieldError("paths_kept", "keeps more paths (" + std::to_string(paths_kept) +
                                                ") than are drawn (paths_drawn = " + std::to_string(paths_drawn) + ")");
  }
  PB_RETURN_IF_ERROR(params::RequireInRange("paths_kept", paths_kept, 1, paths_drawn));
  PB_RETURN_IF_ERROR(params::RequireInRange("phi_bin_rad", phi_bin_rad, M_PI / 64, M_PI));
  PB_RETURN_IF_ERROR(params::RequireInRange("log_delta_bin", log_delta_bin, 0.01, 10.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("bin_margin", bin_margin, 0.0, 0.5));
  PB_RETURN_IF_ERROR(params::RequireInRange("min_step_px", min_step_px, 0.0, 10000.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("max_per_view", max_per_view, 1, 10000000));
  PB_RETURN_IF_ERROR(params::RequireInRange("path_seed", path_seed, 0, 2147483647));
  PB_RETURN_IF_ERROR(params::RequireInRange("lambda_px_per_rad", lambda_px_per_rad, 0.0, 1e6));
  PB_RETURN_IF_ERROR(params::RequireInRange("beta_px", beta_px, 0.1, 1000.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("ice_steps", ice_steps, 0, 1000));
  PB_RETURN_IF_ERROR(params::RequireFinite("alpha", alpha));
  PB_RETURN_IF_ERROR(params::RequireInRange("max_entries_per_key", max_entries_per_key, 1, 1000000));
  PB_RETURN_IF_ERROR(params::RequireInRange("min_scale", min_scale, 1e-3, 1e3));
  PB_RETURN_IF_ERROR(params::RequireInRange("max_scale", max_scale, min_scale, 1e3));
  PB_RETURN_IF_ERROR(params::RequireInRange("max_anisotropy", max_anisotropy, 1.0, 1e3));
  PB_RETURN_IF_ERROR(params::RequireInRange("max_pairs", max_pairs, 0, 2147483647));
  PB_RETURN_IF_ERROR(params::RequireInRange("time_budget_ms", time_budget_ms, 0.0, 1e7));
  PB_RETURN_IF_ERROR(params::RequireInRange("fg_grey_levels", fg_grey_levels, 0.0, 255.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("nms_iou", nms_iou, 0.0, 1.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("depth_window_px", depth_window_px, 0, 100));
  return Status::Ok();
}

LibrarySettings EdgeletDetectorParams::Library() const {
  return {n, eps, paths_drawn, paths_kept, phi_bin_rad, log_delta_bin, min_step_px, max_per_view};
}

SearchSettings EdgeletDetectorParams::Search() const {
  SearchSettings s;
  s.eps = search_eps > 0 ? search_eps : eps;
  s.min_step_px = min_step_px, s.phi_bin_rad = phi_bin_rad, s.log_delta_bin = log_delta_bin;
  s.bin_margin = bin_margin;
  s.step_choice = step_choice;
  s.ice = {lambda_px_per_rad, beta_px, ice_steps, cost_ratio};
  s.alpha = alpha, s.max_entries_per_key = max_entries_per_key, s.verify_order = verify_order;
  s.min_scale = min_scale, s.max_scale = max_scale, s.max_anisotropy = max_anisotropy;
  s.greedy_removal = greedy_removal, s.max_pairs = max_pairs, s.time_budget_ms = time_budget_ms;
  return s;
}

namespace {

// The corners of the view's foreground pixels (see fg_grey_levels in the header).
std::vector<cv::Point2f> ForegroundCorners(const cv::Mat& grey, double fg_grey_levels) {
  std::vector<uchar> border;
  for (int x = 0; x < grey.cols; ++x) border.push_back(grey.at<uchar>(0, x)), border.push_back(grey.at<uchar>(grey.rows - 1, x));
  for (int y = 0; y < grey.rows; ++y) border.push_back(grey.at<uchar>(y, 0)), border.push_back(grey.at<uchar>(y, grey.cols - 1));
  std::nth_element(border.begin(), border.begin() + border.size() / 2, border.end());
  cv::Mat diff, mask;
  cv::absdiff(grey, cv::Scalar(border[border.size() / 2]), diff);
  cv::compare(diff, cv::Scalar(fg_grey_levels), mask, cv::CMP_GT);
  cv::morphologyEx(mask, mask, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
  std::vector<cv::Point2f> points;
  std::vector<cv::Point> pixels;
  cv::findNonZero(mask, pixels);
  // Pixel (u, v) covers [u, u + 1) x [v, v + 1): its four corners bound the outline.
  for (const cv::Point& p : pixels) {
    for (int c = 0; c < 4; ++c) points.emplace_back(float(p.x + (c & 1)), float(p.y + (c >> 1)));
  }
  return points;
}

// The view's outline (see view_box in the header).
std::vector<std::array<double, 2>> Outline(const cv::Mat& grey, ViewBox kind, double fg_grey_levels,
                                           const std::vector<cv::Vec4f>& segments) {
  if (kind == ViewBox::kImage) {
    const double w = grey.cols, h = grey.rows;
    return {{0, 0}, {w, 0}, {w, h}, {0, h}};
  }
  std::vector<cv::Point2f> points;
  if (kind == ViewBox::kForeground) points = ForegroundCorners(grey, fg_grey_levels);
  if (points.empty()) {
    for (const cv::Vec4f& s : segments) points.emplace_back(s[0], s[1]), points.emplace_back(s[2], s[3]);
  }
  std::vector<std::array<double, 2>> outline;
  if (points.empty()) return outline;
  std::vector<cv::Point2f> hull;
  cv::convexHull(points, hull);
  for (const cv::Point2f& p : hull) outline.push_back({p.x, p.y});
  return outline;
}

double BoxIou(const ImageBox& a, const ImageBox& b) {
  const double w = std::min(a.x_max, b.x_max) - std::max(a.x_min, b.x_min);
  const double h = std::min(a.y_max, b.y_max) - std::max(a.y_min, b.y_min);
  if (w <= 0 || h <= 0) return 0.0;
  return w * h / (a.width() * a.height() + b.width() * b.height() - w * h);
}

}  // namespace

Result<std::unique_ptr<ObjectDetector2d>> EdgeletDetector::Create(const nlohmann::json& j) {
  return params::CreateMethod<ObjectDetector2d, EdgeletDetector, EdgeletDetectorParams>(j);
}

EdgeletDetector::EdgeletDetector(const EdgeletDetectorParams& params) : params_(params) {
  PB_CHECK(params_.Validate().ok()) << params_.Validate().message();
}

nlohmann::json EdgeletDetector::ParamsJson() const { return params::ToJson(params_); }

Status EdgeletDetector::Train(const std::vector<LabeledSample>& views) {
  if (views.empty()) return InvalidInput(std::string(kName) + ": no training views");
  std::vector<ViewModel> models;
  std::vector<std::optional<ViewDepth>> depths;
  int skipped = 0;
  for (const LabeledSample& v : views) {
    if (v.label.empty()) return InvalidInput(std::string(kName) + ": sample \"" + v.sample.id + "\" has no label");
    Result<cv::Mat> grey = GreyImage(v.sample, kName);
    if (!grey.ok()) return grey.status();
    Result<std::vector<cv::Vec4f>> segments = DetectSegments(grey.value(), params_.line_detector, params_.min_edgelet_px);
    if (!segments.ok()) return InternalError(std::string(kName) + ": sample \"" + v.sample.id + "\": " + segments.status().message());
    ViewModel m{v.label, v.sample.id,
                CutSegments(segments.value(), params_.edgelet_px, params_.min_edgelet_px, params_.cut), {}};
    if (int(m.edgelets.size()) < params_.n) {
      ++skipped;
      continue;
    }
    m.outline = Outline(grey.value(), params_.view_box, params_.fg_grey_levels, segments.value());
    depths.push_back(MakeViewDepth(v.sample.depth, v.sample.intrinsics, m.edgelets, params_.depth_window_px));
    models.push_back(std::move(m));
  }
  if (models.empty()) {
    return InvalidInput(std::string(kName) + ": none of the " + std::to_string(views.size()) +
                        " training views has " + std::to_string(params_.n) + " edgelets");
  }
  std::vector<std::vector<Edgelet>> edgelets;
  for (const ViewModel& m : models) edgelets.push_back(m.edgelets);
  Rng rng(StreamSeed(uint64_t(params_.path_seed), kName, "paths"));
  Result<std::vector<PathLibrary>> libraries = TrainLibraries(edgelets, params_.Library(), rng, rank_counts_.get());
  if (!libraries.ok()) return InvalidInput(std::string(kName) + ": " + libraries.status().message());
  views_ = std::move(models);
  view_depth_ = std::move(depths);
  libraries_ = std::move(libraries).value();
  skipped_views_ = skipped;
  return Status::Ok();
}

SearchOutcome EdgeletDetector::SearchEdgelets(const std::vector<Edgelet>& edgelets, uint64_t seed,
                                              SearchTrace* trace) const {
  return RunSearch(edgelets, seed, params_.Search(), trace);
}

SearchOutcome EdgeletDetector::SearchEdgelets(const std::vector<Edgelet>& edgelets, uint64_t seed,
                                              const SearchControl& control, SearchTrace* trace) const {
  SearchSettings settings = params_.Search();
  settings.max_pairs = control.max_pairs, settings.time_budget_ms = control.time_budget_ms;
  settings.stop_after = control.stop_after;
  return RunSearch(edgelets, seed, settings, trace);
}

SearchOutcome EdgeletDetector::RunSearch(const std::vector<Edgelet>& edgelets, uint64_t seed,
                                         const SearchSettings& settings, SearchTrace* trace) const {
  PB_CHECK(!libraries_.empty());
  Rng rng(StreamSeed(seed, kName, "search"));
  return SearchFrame(edgelets, libraries_, views_, settings, rng, trace);
}

Result<std::vector<Edgelet>> EdgeletDetector::Edgelets(const cv::Mat& grey) const {
  return ExtractEdgelets(grey, params_.line_detector, params_.edgelet_px, params_.min_edgelet_px, params_.cut);
}

Result<std::vector<Edgelet>> EdgeletDetector::ImageEdgelets(const Sample& image) const {
  PB_ASSIGN_OR_RETURN(cv::Mat grey, GreyImage(image, kName));
  return Edgelets(grey);
}

std::optional<ImageBox> EdgeletDetector::MatchBox(const FrameMatch& m, int width, int height) const {
  const ViewModel& view = views_[size_t(m.view)];
  ImageBox box{1e300, 1e300, -1e300, -1e300};
  for (const auto& p : view.outline) {
    const Edgelet q = m.H.Map({p[0], p[1], 0});
    box.x_min = std::min(box.x_min, q.x), box.y_min = std::min(box.y_min, q.y);
    box.x_max = std::max(box.x_max, q.x), box.y_max = std::max(box.y_max, q.y);
  }
  box.x_min = std::max(box.x_min, 0.0), box.y_min = std::max(box.y_min, 0.0);
  box.x_max = std::min(box.x_max, double(width)), box.y_max = std::min(box.y_max, double(height));
  if (!(box.x_max > box.x_min && box.y_max > box.y_min)) return std::nullopt;
  return box;
}

bool EdgeletDetector::FrameEdgelets(const Sample& image, DetectionResult* result, std::vector<Edgelet>* edgelets,
                                    cv::Size* size) const {
  if (libraries_.empty()) {
    result->status = InvalidInput(std::string(kName) + ": not trained (Train must succeed before Detect)");
    return false;
  }
  ScopedStageTimer edgelet_timer(&result->times, "edgelets");
  Result<cv::Mat> grey = GreyImage(image, kName);
  if (!grey.ok()) {
    result->status = grey.status();
    return false;
  }
  Result<std::vector<Edgelet>> edgelets_or = Edgelets(grey.value());
  edgelet_timer.Stop();
  if (!edgelets_or.ok()) {
    result->status =
        InternalError(std::string(kName) + ": sample \"" + image.id + "\": " + edgelets_or.status().message());
    return false;
  }
  *edgelets = std::move(edgelets_or).value();
  *size = grey->size();
  return true;
}

DetectionResult EdgeletDetector::Detect(const Sample& image) const {
  DetectionResult result;
  std::vector<Edgelet> edgelets;
  cv::Size size;
  if (!FrameEdgelets(image, &result, &edgelets, &size)) return result;
  ScopedStageTimer search_timer(&result.times, "search");
  const SearchOutcome outcome = SearchEdgelets(edgelets, image.seed);
  search_timer.Stop();
  ScopedStageTimer box_timer(&result.times, "boxes");
  std::vector<Detection2d> all;
  AddDetections(outcome, edgelets, image, size.width, size.height, /*pose=*/false, &all);
  Suppress(std::move(all), &result);
  return result;
}

DetectionResult EdgeletDetector::DetectInRegions(const Sample& image, const std::vector<ImageBox>& regions) const {
  DetectionResult result;
  std::vector<Edgelet> edgelets;
  cv::Size size;
  if (!FrameEdgelets(image, &result, &edgelets, &size)) return result;
  const bool pose = !image.depth.data.empty() && image.intrinsics.has_value();
  std::vector<Detection2d> all;
  for (size_t r = 0; r < regions.size(); ++r) {
    const ImageBox& box = regions[r];
    std::vector<Edgelet> inside;
    for (const Edgelet& e : edgelets) {
      if (e.x >= box.x_min && e.x < box.x_max && e.y >= box.y_min && e.y < box.y_max) inside.push_back(e);
    }
    ScopedStageTimer search_timer(&result.times, "search");
    const SearchOutcome outcome = SearchEdgelets(inside, StreamSeed(image.seed, "region", std::to_string(r)));
    search_timer.Stop();
    ScopedStageTimer box_timer(&result.times, "boxes");
    AddDetections(outcome, inside, image, size.width, size.height, pose, &all);
  }
  Suppress(std::move(all), &result);
  return result;
}

void EdgeletDetector::AddDetections(const SearchOutcome& outcome, const std::vector<Edgelet>& edgelets,
                                    const Sample& image, int width, int height, bool pose,
                                    std::vector<Detection2d>* all) const {
  for (const FrameMatch& m : outcome.matches) {
    const std::optional<ImageBox> box = MatchBox(m, width, height);
    if (!box) continue;
    const ViewModel& view = views_[size_t(m.view)];
    Detection2d d{view.label, *box, -m.cost, view.id, std::nullopt};
    if (pose && view_depth_[size_t(m.view)]) {
      std::vector<Edgelet> explained;
      for (int e : m.explained) explained.push_back(edgelets[size_t(e)]);
      d.T_cam_obj = PoseFromMatch(*view_depth_[size_t(m.view)], m.H, m.matched_view, explained, image.depth,
                                  *image.intrinsics, params_.depth_window_px);
    }
    all->push_back(std::move(d));
  }
}

void EdgeletDetector::Suppress(std::vector<Detection2d> all, DetectionResult* result) const {
  std::sort(all.begin(), all.end(), [](const Detection2d& a, const Detection2d& b) {
    return std::make_tuple(-a.score, a.label, a.box.x_min, a.box.y_min, a.template_id) <
           std::make_tuple(-b.score, b.label, b.box.x_min, b.box.y_min, b.template_id);
  });
  for (Detection2d& d : all) {
    const bool overlaps = std::any_of(result->detections.begin(), result->detections.end(), [&](const Detection2d& k) {
      return k.label == d.label && BoxIou(k.box, d.box) > params_.nms_iou;
    });
    if (!overlaps) result->detections.push_back(std::move(d));
  }
}

}  // namespace perceptbench::p04
