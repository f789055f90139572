#include "methods/baselines/opencv_images/template_matching.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <exception>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "datasets/core/check.h"
#include "datasets/core/param_checks.h"
#include "datasets/core/params_codec.h"
#include "methods/baselines/opencv_images/box_suppression.h"
#include "methods/baselines/opencv_images/image_input.h"

namespace perceptbench {

Status TemplateMatchingParams::Validate() const {
  PB_RETURN_IF_ERROR(params::RequireInRange("min_score", min_score, -1.0, 1.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("scale_min", scale_min, 0.05, 20.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("scale_max", scale_max, scale_min, 20.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("scale_steps", scale_steps, 1, 100));
  PB_RETURN_IF_ERROR(params::RequireInRange("max_per_template", max_per_template, 1, 1000));
  PB_RETURN_IF_ERROR(params::RequireInRange("nms_iou", nms_iou, 0.0, 1.0));
  return Status::Ok();
}

namespace {

int CvMode(TemplateMatchMode mode) {
  switch (mode) {
    case TemplateMatchMode::kCcoeffNormed:
      return cv::TM_CCOEFF_NORMED;
    case TemplateMatchMode::kCcorrNormed:
      return cv::TM_CCORR_NORMED;
    case TemplateMatchMode::kSqdiffNormed:
      return cv::TM_SQDIFF_NORMED;
  }
  return cv::TM_CCOEFF_NORMED;
}

// The peaks of one template at one size in `image` (see the header), appended to `out`.
void MatchOne(const cv::Mat& image, const cv::Mat& templ, const TemplateMatchingParams& p, const std::string& label,
              const std::string& id, std::vector<Detection2d>* out) {
  cv::Mat response;
  cv::matchTemplate(image, templ, response, CvMode(p.mode));
  if (p.mode == TemplateMatchMode::kSqdiffNormed) response = 1.0 - response;
  cv::patchNaNs(response, -FLT_MAX);
  for (int peak = 0; peak < p.max_per_template; ++peak) {
    double best = 0;
    cv::Point at;
    cv::minMaxLoc(response, nullptr, &best, nullptr, &at);
    if (!(best >= p.min_score)) break;
    Detection2d d;
    d.label = label;
    d.template_id = id;
    d.score = best;
    d.box = {double(at.x), double(at.y), double(at.x + templ.cols), double(at.y + templ.rows)};
    out->push_back(std::move(d));
    const cv::Rect window(at.x - templ.cols / 2, at.y - templ.rows / 2, templ.cols, templ.rows);
    response(window & cv::Rect(0, 0, response.cols, response.rows)).setTo(-FLT_MAX);
  }
}

}  // namespace

Result<std::unique_ptr<ObjectDetector2d>> TemplateMatchingDetector::Create(const nlohmann::json& j) {
  return params::CreateMethod<ObjectDetector2d, TemplateMatchingDetector, TemplateMatchingParams>(j);
}

TemplateMatchingDetector::TemplateMatchingDetector(const TemplateMatchingParams& params) : params_(params) {
  PB_CHECK(params_.Validate().ok()) << params_.Validate().message();
}

nlohmann::json TemplateMatchingDetector::ParamsJson() const { return params::ToJson(params_); }

Status TemplateMatchingDetector::Train(const std::vector<LabeledSample>& views) {
  if (views.empty()) return InvalidInput(std::string(kName) + ": no training views");
  std::vector<Template> templates;
  for (const LabeledSample& v : views) {
    if (v.label.empty()) return InvalidInput(std::string(kName) + ": sample \"" + v.sample.id + "\" has no label");
    Result<cv::Mat> grey = GreyImage(v.sample, kName);
    if (!grey.ok()) return grey.status();
    Template t{v.label, v.sample.id, Image<uint8_t>(grey->cols, grey->rows, 1)};
    std::copy(grey->datastart, grey->dataend, t.grey.data.begin());
    templates.push_back(std::move(t));
  }
  templates_ = std::move(templates);
  return Status::Ok();
}

DetectionResult TemplateMatchingDetector::Detect(const Sample& image) const {
  DetectionResult result;
  if (templates_.empty()) {
    result.status = InvalidInput(std::string(kName) + ": not trained (Train must succeed before Detect)");
    return result;
  }
  ScopedStageTimer image_timer(&result.times, "image");
  Result<cv::Mat> grey = GreyImage(image, kName);
  image_timer.Stop();
  if (!grey.ok()) {
    result.status = grey.status();
    return result;
  }
  std::vector<Detection2d> all;
  try {
    ScopedStageTimer timer(&result.times, "matching");
    for (const Template& t : templates_) {
      const cv::Mat templ(t.grey.height, t.grey.width, CV_8UC1, const_cast<uint8_t*>(t.grey.data.data()));
      for (double s : GeometricScales(params_.scale_min, params_.scale_max, params_.scale_steps)) {
        const cv::Size size(int(std::lround(templ.cols * s)), int(std::lround(templ.rows * s)));
        if (size.width < kMinImageSide || size.height < kMinImageSide || size.width > grey->cols ||
            size.height > grey->rows) {
          continue;
        }
        cv::Mat scaled = templ;
        if (size != templ.size()) cv::resize(templ, scaled, size, 0, 0, s < 1.0 ? cv::INTER_AREA : cv::INTER_LINEAR);
        MatchOne(grey.value(), scaled, params_, t.label, t.id, &all);
      }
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
