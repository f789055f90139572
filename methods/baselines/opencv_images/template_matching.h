// opencv_template_matching: 2D detection by OpenCV template matching (cv::matchTemplate), the
// detection baseline of issue 15. Every training image is one template of its label. At each of
// `scales` (geometric steps from scale_min to scale_max; 1 step = the template's own size) the grey
// template slides over the grey image; the `max_per_template` highest peaks with a score >= min_score
// become detections (each peak suppresses the template-sized window around it), then detections of
// one label that overlap an earlier, higher-scoring one by IoU > nms_iou are dropped (greedy NMS).
// Scores: the normalised correlation of `mode` (sqdiff_normed as 1 - the squared difference), so
// higher is better for every mode. No pose.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <array>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "datasets/core/image.h"
#include "datasets/core/status.h"
#include "methods/api/object_detector_2d.h"

namespace perceptbench {

/// cv::TemplateMatchModes, the normalised ones.
enum class TemplateMatchMode { kCcoeffNormed, kCcorrNormed, kSqdiffNormed };
inline std::array<std::pair<TemplateMatchMode, const char*>, 3> EnumNames(TemplateMatchMode) {
  return {{{TemplateMatchMode::kCcoeffNormed, "ccoeff_normed"},
           {TemplateMatchMode::kCcorrNormed, "ccorr_normed"},
           {TemplateMatchMode::kSqdiffNormed, "sqdiff_normed"}}};
}

struct TemplateMatchingParams {
  // Zero-mean normalised cross-correlation: invariant to gain and offset of the intensities (the
  // usual choice for template matching under lighting change; OpenCV's tutorial default is sqdiff).
  TemplateMatchMode mode = TemplateMatchMode::kCcoeffNormed;
  // Lowest score kept. A choice: ZNCC >= 0.5 is "clearly correlated" for textured templates; not tuned.
  double min_score = 0.5;
  // Template scale range and the number of geometric steps over it (1 step: scale_min only).
  double scale_min = 1.0;
  double scale_max = 1.0;
  int scale_steps = 1;
  // Peaks kept per template and scale before NMS (a choice: a few instances per image).
  int max_per_template = 5;
  // Greedy per-label NMS threshold (a choice: the common 0.3 of sliding-window detectors).
  double nms_iou = 0.3;

  Status Validate() const;
  template <class F>
  void VisitFields(F&& f) {
    f("mode", mode);
    f("min_score", min_score);
    f("scale_min", scale_min);
    f("scale_max", scale_max);
    f("scale_steps", scale_steps);
    f("max_per_template", max_per_template);
    f("nms_iou", nms_iou);
  }
};

class TemplateMatchingDetector final : public ObjectDetector2d {
 public:
  static constexpr const char* kName = "opencv_template_matching";

  static Result<std::unique_ptr<ObjectDetector2d>> Create(const nlohmann::json& params);
  /// REQUIRES: params.Validate().ok() (checked).
  explicit TemplateMatchingDetector(const TemplateMatchingParams& params);

  std::string Name() const override { return kName; }
  nlohmann::json ParamsJson() const override;
  /// Each view's rgb is a template (at least 8 x 8 pixels).
  Status Train(const std::vector<LabeledSample>& views) override;
  /// Stages: image, matching, nms.
  DetectionResult Detect(const Sample& image) const override;

 private:
  struct Template {
    std::string label, id;
    Image<uint8_t> grey;  // 1 channel
  };
  TemplateMatchingParams params_;
  std::vector<Template> templates_;
};

}  // namespace perceptbench
