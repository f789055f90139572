// opencv_linemod: 2D detection by OpenCV's LINE-2D / LINEMOD template matching (cv::linemod, opencv_contrib
// rgbd; Hinterstoisser et al., "Gradient Response Maps for Real-Time Detection of Texture-Less Objects", PAMI
// 2012, and "Multimodal Templates for Real-Time Detection of Texture-less Objects in Heavily Cluttered Scenes",
// ICCV 2011). The texture-minimal detector of the same years as p04, run beside it on identical data
// (experiments/p04_edgelets/linemod.yaml, beyond the paper).
//
// Training: every view is one template per scale (`scale_min` .. `scale_max` in `scale_steps` geometric steps;
// LINE-2D is not scale invariant): the view's rgb (and, with depth normals, its depth) resized, its object mask
// = depth > 0 where the view has depth (OpenCV then takes the colour-gradient features on the mask's outline:
// the silhouette), else the whole view (features anywhere). A view of too little gradient (fewer than the
// modality's 63 features) gives no template at that scale and is counted, not an error; a label with no
// template at any scale is an error naming its first view.
// Detection: cv::linemod::Detector::match at `min_similarity` (percent), each match a box of its template's
// object at the match's position, score = similarity / 100 in [0, 1]; then greedy per-label NMS at `nms_iou`.
// The response maps are spread over T = 5 pixels, so a match lands anywhere within +-2 px of the object; each
// position is refined to the pixel by the count of features whose quantised orientation is found at their exact
// pixel (not spread), over shifts within +-T/2.
// Images are padded (right and bottom; colour replicated, depth 0) to a multiple of 80 px, the sizes the default two-level pyramid
// (T = 5, 8) needs; boxes are clipped to the image. No pose.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <array>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "datasets/core/status.h"
#include "methods/api/object_detector_2d.h"

namespace cv::linemod {
class Detector;
}  // namespace cv::linemod

namespace perceptbench {

struct LinemodParams {
  enum class Modalities {
    kColorGradient,             // LINE-2D: quantised colour gradients only (cv::linemod::getDefaultLINE)
    kColorGradientDepthNormal,  // LINEMOD: plus quantised depth normals (getDefaultLINEMOD); needs depth
  };
  // The image only, as p04's edgelet detector sees it (its data set's images carry no depth it uses).
  Modalities modalities = Modalities::kColorGradient;
  // Lowest similarity kept, percent: 80, the matching_threshold of OpenCV's linemod sample (samples/cpp/
  // linemod.cpp in opencv_contrib); an experiment drawing a score curve lowers it.
  double min_similarity = 80.0;
  // Template scale range and the number of geometric steps over it (1 step: scale_min only).
  double scale_min = 1.0;
  double scale_max = 1.0;
  int scale_steps = 1;
  // Greedy per-label NMS threshold (as opencv_template_matching: the common 0.3 of sliding-window detectors).
  double nms_iou = 0.3;

  Status Validate() const;
  template <class F>
  void VisitFields(F&& f) {
    f("modalities", modalities);
    f("min_similarity", min_similarity);
    f("scale_min", scale_min);
    f("scale_max", scale_max);
    f("scale_steps", scale_steps);
    f("nms_iou", nms_iou);
  }
};

inline std::array<std::pair<LinemodParams::Modalities, const char*>, 2> EnumNames(LinemodParams::Modalities) {
  return {{{LinemodParams::Modalities::kColorGradient, "color_gradient"},
           {LinemodParams::Modalities::kColorGradientDepthNormal, "color_gradient_depth_normal"}}};
}

class LinemodDetector final : public ObjectDetector2d {
 public:
  static constexpr const char* kName = "opencv_linemod";

  static Result<std::unique_ptr<ObjectDetector2d>> Create(const nlohmann::json& params);
  /// REQUIRES: params.Validate().ok() (checked).
  explicit LinemodDetector(const LinemodParams& params);
  ~LinemodDetector() override;

  std::string Name() const override { return kName; }
  nlohmann::json ParamsJson() const override;
  /// Each view's rgb (3 channels; with depth normals also its depth) at every scale is a template.
  Status Train(const std::vector<LabeledSample>& views) override;
  /// Stages: image, matching, nms.
  DetectionResult Detect(const Sample& image) const override;

  /// Templates kept and views x scales that gave none, after the last successful Train.
  int templates() const { return static_cast<int>(templates_.size()); }
  int views_without_template() const { return views_without_template_; }

 private:
  // What a match of one template means: its view and the object's box relative to the template's features.
  struct TemplateInfo {
    std::string view_id;
    double dx = 0, dy = 0;          // object box corner minus the features' box corner, pixels
    double width = 0, height = 0;   // the object's box at the template's scale, pixels
  };

  LinemodParams params_;
  std::shared_ptr<cv::linemod::Detector> detector_;
  std::map<std::pair<std::string, int>, TemplateInfo> templates_;  // (class id = label, template id)
  int views_without_template_ = 0;
};

}  // namespace perceptbench
