#include "methods/baselines/opencv_images/linemod_detector.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/rgbd/linemod.hpp>

#include <algorithm>
#include <cmath>
#include <exception>
#include <nlohmann/json.hpp>

#include "datasets/core/check.h"
#include "datasets/core/param_checks.h"
#include "datasets/core/params_codec.h"
#include "methods/baselines/opencv_images/box_suppression.h"
#include "methods/baselines/opencv_images/image_input.h"

namespace perceptbench {

Status LinemodParams::Validate() const {
  PB_RETURN_IF_ERROR(params::RequireInRange("min_similarity", min_similarity, 0.0, 100.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("scale_min", scale_min, 0.05, 20.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("scale_max", scale_max, scale_min, 20.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("scale_steps", scale_steps, 1, 100));
  PB_RETURN_IF_ERROR(params::RequireInRange("nms_iou", nms_iou, 0.0, 1.0));
  return Status::Ok();
}

namespace {

// Image sides the default pyramid accepts: level l (0, 1) is linearised in blocks of T_l = 5, 8 pixels, so
// each side must be a multiple of lcm(5, 2 x 8) = 80.
constexpr int kPadMultiple = 80;

bool WithDepth(const LinemodParams& p) { return p.modalities == LinemodParams::Modalities::kColorGradientDepthNormal; }

// The sample's image as 8-bit 3 channels (grey replicated), after the shared boundary check of GreyImage.
Result<cv::Mat> ColourImage(const Sample& s) {
  PB_ASSIGN_OR_RETURN(cv::Mat grey, GreyImage(s, LinemodDetector::kName));
  if (s.rgb.channels == 1) {
    cv::Mat colour;
    cv::cvtColor(grey, colour, cv::COLOR_GRAY2BGR);
    return colour;
  }
  cv::Mat rgb(s.rgb.height, s.rgb.width, CV_8UC3, const_cast<uint8_t*>(s.rgb.data.data()));
  return rgb.clone();
}

// Depth in millimetres (CV_16U, 0 = none), the unit cv::linemod::DepthNormal reads; empty without depth.
cv::Mat DepthMm(const Sample& s) {
  if (s.depth.empty()) return cv::Mat();
  cv::Mat mm(s.depth.height, s.depth.width, CV_16UC1);
  for (int v = 0; v < s.depth.height; ++v) {
    for (int u = 0; u < s.depth.width; ++u) {
      const float z = s.depth.at(u, v);
      mm.at<uint16_t>(v, u) = std::isfinite(z) && z > 0 ? uint16_t(std::min(65535.0f, std::round(z * 1000.0f))) : 0;
    }
  }
  return mm;
}

// The image padded right and bottom to a multiple of kPadMultiple: colour by replicating the border (no step
// edge for the gradients to find), depth with 0 (no return).
cv::Mat Padded(const cv::Mat& m, int border) {
  const int w = (m.cols + kPadMultiple - 1) / kPadMultiple * kPadMultiple;
  const int h = (m.rows + kPadMultiple - 1) / kPadMultiple * kPadMultiple;
  if (w == m.cols && h == m.rows) return m;
  cv::Mat out;
  cv::copyMakeBorder(m, out, 0, h - m.rows, 0, w - m.cols, border, cv::Scalar::all(0));
  return out;
}

// The match's position refined to the pixel. The response maps are spread over T x T pixels (T = 5 at level 0),
// so the similarity is flat within about +-T/2 and the match lands anywhere there; the refinement takes the shift
// in [-T/2, T/2]^2 at which most of the template's level-0 features (all modalities) find their own quantised
// orientation at their exact pixel (un-spread), the smallest shift on ties.
cv::Point RefinedShift(const cv::linemod::Match& m, const std::vector<cv::linemod::Template>& templates,
                       const std::vector<cv::Mat>& quantized, int modalities, int T) {
  const int r = T / 2;
  int best = -1;
  cv::Point shift(0, 0);
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      int hits = 0;
      for (int i = 0; i < modalities; ++i) {
        const cv::Mat& q = quantized[size_t(i)];  // level 0 of modality i
        for (const cv::linemod::Feature& f : templates[size_t(i)].features) {
          const int x = m.x + dx + f.x, y = m.y + dy + f.y;
          if (x < 0 || y < 0 || x >= q.cols || y >= q.rows) continue;
          hits += (q.at<uint8_t>(y, x) & (1 << f.label)) != 0;
        }
      }
      const bool closer = std::abs(dx) + std::abs(dy) < std::abs(shift.x) + std::abs(shift.y);
      if (hits > best || (hits == best && closer)) best = hits, shift = {dx, dy};
    }
  }
  return shift;
}

}  // namespace

Result<std::unique_ptr<ObjectDetector2d>> LinemodDetector::Create(const nlohmann::json& j) {
  return params::CreateMethod<ObjectDetector2d, LinemodDetector, LinemodParams>(j);
}

LinemodDetector::LinemodDetector(const LinemodParams& params) : params_(params) {
  PB_CHECK(params_.Validate().ok()) << params_.Validate().message();
}

LinemodDetector::~LinemodDetector() = default;

nlohmann::json LinemodDetector::ParamsJson() const { return params::ToJson(params_); }

Status LinemodDetector::Train(const std::vector<LabeledSample>& views) {
  if (views.empty()) return InvalidInput(std::string(kName) + ": no training views");
  std::shared_ptr<cv::linemod::Detector> detector =
      WithDepth(params_) ? cv::linemod::getDefaultLINEMOD() : cv::linemod::getDefaultLINE();
  std::map<std::pair<std::string, int>, TemplateInfo> templates;
  std::map<std::string, std::string> first_view_of;  // label -> its first view, for the error message
  int without = 0;
  try {
    for (const LabeledSample& v : views) {
      if (v.label.empty()) return InvalidInput(std::string(kName) + ": sample \"" + v.sample.id + "\" has no label");
      PB_ASSIGN_OR_RETURN(cv::Mat colour, ColourImage(v.sample));
      const cv::Mat depth = DepthMm(v.sample);
      if (WithDepth(params_) && depth.empty()) {
        return InvalidInput(std::string(kName) + ": sample \"" + v.sample.id + "\" has no depth (modalities " +
                            "color_gradient_depth_normal)");
      }
      first_view_of.emplace(v.label, v.sample.id);
      // The object: depth > 0 where the view has depth (cv::linemod then takes its colour-gradient features on
      // the mask's outline, the silhouette), else the whole view (no mask: features anywhere in it).
      const cv::Mat mask = depth.empty() ? cv::Mat() : cv::Mat(depth > 0);
      for (double s : GeometricScales(params_.scale_min, params_.scale_max, params_.scale_steps)) {
        const cv::Size size(int(std::lround(colour.cols * s)), int(std::lround(colour.rows * s)));
        if (size.width < kMinImageSide || size.height < kMinImageSide) {
          ++without;
          continue;
        }
        cv::Mat c = colour, d = depth, m = mask;
        if (size != colour.size()) {
          cv::resize(colour, c, size, 0, 0, s < 1.0 ? cv::INTER_AREA : cv::INTER_LINEAR);
          if (!depth.empty()) cv::resize(depth, d, size, 0, 0, cv::INTER_NEAREST);
          if (!mask.empty()) cv::resize(mask, m, size, 0, 0, cv::INTER_NEAREST);
        }
        const cv::Rect object = m.empty() ? cv::Rect(cv::Point(0, 0), size) : cv::boundingRect(m);
        if (object.area() == 0) {
          ++without;
          continue;
        }
        std::vector<cv::Mat> sources = {c};
        if (WithDepth(params_)) sources.push_back(d);
        cv::Rect features;
        const int id = detector->addTemplate(sources, v.label, m, &features);
        if (id < 0) {
          ++without;
          continue;
        }
        templates[{v.label, id}] = {v.sample.id, double(object.x - features.x), double(object.y - features.y),
                                    double(object.width), double(object.height)};
      }
    }
  } catch (const std::exception& e) {
    return InternalError(std::string(kName) + ": OpenCV while training: " + e.what());
  }
  for (const auto& [label, view] : first_view_of) {
    if (detector->numTemplates(label) == 0) {
      return InvalidInput(std::string(kName) + ": no view of \"" + label + "\" (first: sample \"" + view +
                          "\") has enough gradient for a template at any scale");
    }
  }
  detector_ = std::move(detector);
  templates_ = std::move(templates);
  views_without_template_ = without;
  return Status::Ok();
}

DetectionResult LinemodDetector::Detect(const Sample& image) const {
  DetectionResult result;
  if (detector_ == nullptr) {
    result.status = InvalidInput(std::string(kName) + ": not trained (Train must succeed before Detect)");
    return result;
  }
  ScopedStageTimer image_timer(&result.times, "image");
  Result<cv::Mat> colour = ColourImage(image);
  if (!colour.ok()) {
    result.status = colour.status();
    return result;
  }
  std::vector<cv::Mat> sources = {Padded(*colour, cv::BORDER_REPLICATE)};
  if (WithDepth(params_)) {
    const cv::Mat depth = DepthMm(image);
    if (depth.empty()) {
      result.status = InvalidInput(std::string(kName) + ": sample \"" + image.id + "\" has no depth (modalities " +
                                   "color_gradient_depth_normal)");
      return result;
    }
    sources.push_back(Padded(depth, cv::BORDER_CONSTANT));
  }
  image_timer.Stop();
  const double W = colour->cols, H = colour->rows;
  std::vector<Detection2d> all;
  try {
    ScopedStageTimer timer(&result.times, "matching");
    std::vector<cv::linemod::Match> matches;
    std::vector<cv::Mat> quantized;  // [level * modalities + modality], un-spread orientations (bit per bin)
    detector_->match(sources, float(params_.min_similarity), matches, {}, quantized);
    const int modalities = static_cast<int>(sources.size());
    for (const cv::linemod::Match& m : matches) {
      const auto it = templates_.find({m.class_id, m.template_id});
      if (it == templates_.end()) continue;
      const TemplateInfo& t = it->second;
      const cv::Point shift =
          RefinedShift(m, detector_->getTemplates(m.class_id, m.template_id), quantized, modalities, detector_->getT(0));
      const double x = m.x + shift.x + t.dx, y = m.y + shift.y + t.dy;
      Detection2d d;
      d.label = m.class_id;
      d.template_id = t.view_id;
      d.score = m.similarity / 100.0;
      d.box = {std::clamp(x, 0.0, W), std::clamp(y, 0.0, H), std::clamp(x + t.width, 0.0, W),
               std::clamp(y + t.height, 0.0, H)};
      if (d.box.width() <= 0 || d.box.height() <= 0) continue;
      all.push_back(std::move(d));
    }
  } catch (const std::exception& e) {
    result.status = InternalError(std::string(kName) + ": sample \"" + image.id + "\": OpenCV: " + e.what());
    return result;
  }
  ScopedStageTimer nms_timer(&result.times, "nms");
  result.detections = SuppressPerLabel(std::move(all), params_.nms_iou);
  return result;
}

}  // namespace perceptbench
