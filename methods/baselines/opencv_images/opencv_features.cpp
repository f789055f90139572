#include "methods/baselines/opencv_images/opencv_features.h"

#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>

#include <algorithm>
#include <cstring>
#include <exception>
#include <nlohmann/json.hpp>
#include <numeric>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "datasets/core/check.h"
#include "datasets/core/param_checks.h"
#include "datasets/core/params_codec.h"
#include "methods/baselines/opencv_images/image_input.h"
#include "methods/baselines/opencv_images/libsiftfast.h"

namespace perceptbench {

Status OpenCvSiftParams::Validate() const {
  PB_RETURN_IF_ERROR(params::RequireInRange("max_features", max_features, 0, 1000000));
  PB_RETURN_IF_ERROR(params::RequireInRange("octave_layers", octave_layers, 1, 10));
  PB_RETURN_IF_ERROR(params::RequireInRange("contrast_threshold", contrast_threshold, 0.0, 1.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("edge_threshold", edge_threshold, 1.0, 1000.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("sigma", sigma, 0.1, 10.0));
  return Status::Ok();
}

Status OpenCvOrbParams::Validate() const {
  PB_RETURN_IF_ERROR(params::RequireInRange("max_features", max_features, 1, 1000000));
  PB_RETURN_IF_ERROR(params::RequireInRange("scale_factor", scale_factor, 1.01, 4.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("levels", levels, 1, 20));
  PB_RETURN_IF_ERROR(params::RequireInRange("edge_threshold", edge_threshold, 1, 255));
  PB_RETURN_IF_ERROR(params::RequireInRange("fast_threshold", fast_threshold, 1, 255));
  return Status::Ok();
}

Status OpenCvAkazeParams::Validate() const {
  PB_RETURN_IF_ERROR(params::RequireInRange("threshold", threshold, 1e-7, 1.0));
  PB_RETURN_IF_ERROR(params::RequireInRange("octaves", octaves, 1, 10));
  PB_RETURN_IF_ERROR(params::RequireInRange("octave_layers", octave_layers, 1, 10));
  return Status::Ok();
}

Status OpenCvFeatureChoice::Validate() const {
  PB_RETURN_IF_ERROR(params::Nested("sift", sift.Validate()));
  PB_RETURN_IF_ERROR(params::Nested("orb", orb.Validate()));
  PB_RETURN_IF_ERROR(params::Nested("akaze", akaze.Validate()));
  // The range always; the library's presence only when it is the chosen detector.
  PB_RETURN_IF_ERROR(params::Nested(
      "libsiftfast", params::RequireInRange("scales_per_octave", libsiftfast.scales_per_octave, 1, 10)));
  if (features == OpenCvFeatureKind::kLibSiftFast) PB_RETURN_IF_ERROR(params::Nested("libsiftfast", libsiftfast.Validate()));
  return Status::Ok();
}

namespace {

cv::Ptr<cv::Feature2D> MakeFeature2D(const OpenCvSiftParams& p) {
  return cv::SIFT::create(p.max_features, p.octave_layers, p.contrast_threshold, p.edge_threshold, p.sigma,
                          p.descriptor_type == SiftDescriptorType::kByte ? CV_8U : CV_32F);
}
cv::Ptr<cv::Feature2D> MakeFeature2D(const OpenCvOrbParams& p) {
  return cv::ORB::create(p.max_features, static_cast<float>(p.scale_factor), p.levels, p.edge_threshold,
                         /*firstLevel=*/0, /*WTA_K=*/2, cv::ORB::HARRIS_SCORE, /*patchSize=*/31, p.fast_threshold);
}
cv::Ptr<cv::Feature2D> MakeFeature2D(const OpenCvAkazeParams& p) {
  return cv::AKAZE::create(cv::AKAZE::DESCRIPTOR_MLDB, /*descriptor_size=*/0, /*descriptor_channels=*/3,
                           static_cast<float>(p.threshold), p.octaves, p.octave_layers, cv::KAZE::DIFF_PM_G2);
}

const char* NameOf(const OpenCvSiftParams&) { return "opencv_sift"; }
const char* NameOf(const OpenCvOrbParams&) { return "opencv_orb"; }
const char* NameOf(const OpenCvAkazeParams&) { return "opencv_akaze"; }
const char* NameOf(const LibSiftFastParams&) { return "libsiftfast"; }

// Descriptor element and row length of a detector's results.
template <class P>
std::pair<DescriptorElement, int> FormatOf(const P& p) {
  const cv::Ptr<cv::Feature2D> detector = MakeFeature2D(p);
  return {detector->descriptorType() == CV_32F ? DescriptorElement::kFloat : DescriptorElement::kBinary,
          detector->descriptorSize()};
}
std::pair<DescriptorElement, int> FormatOf(const LibSiftFastParams&) { return {DescriptorElement::kFloat, 128}; }
std::pair<DescriptorElement, int> FormatOf(const OpenCvSiftParams& p) {
  return {p.descriptor_type == SiftDescriptorType::kByte ? DescriptorElement::kByte : DescriptorElement::kFloat, 128};
}

// Keypoints and descriptors of a grey image. A detector per call: cv::Feature2D objects are not documented as
// safe for concurrent use.
template <class P>
Status DetectAndCompute(const P& p, const cv::Mat& grey, std::vector<cv::KeyPoint>* keypoints, cv::Mat* descriptors) {
  MakeFeature2D(p)->detectAndCompute(grey, cv::noArray(), *keypoints, *descriptors);
  return Status::Ok();
}
Status DetectAndCompute(const LibSiftFastParams& p, const cv::Mat& grey, std::vector<cv::KeyPoint>* keypoints,
                        cv::Mat* descriptors) {
  return LibSiftFastDetectAndCompute(grey, p, keypoints, descriptors);
}

// Keypoints + descriptor rows in the canonical order of the header.
LocalFeatures CanonicalFeatures(const Sample& sample, const std::vector<cv::KeyPoint>& keypoints,
                                const cv::Mat& descriptors, DescriptorElement element, int dims) {
  const size_t row_bytes = static_cast<size_t>(dims) * (element == DescriptorElement::kFloat ? sizeof(float) : 1);
  std::vector<size_t> order(keypoints.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    const cv::KeyPoint& ka = keypoints[a];
    const cv::KeyPoint& kb = keypoints[b];
    const auto ta = std::make_tuple(ka.pt.y, ka.pt.x, ka.size, ka.angle, ka.response);
    const auto tb = std::make_tuple(kb.pt.y, kb.pt.x, kb.size, kb.angle, kb.response);
    if (ta != tb) return ta < tb;
    const int c = std::memcmp(descriptors.ptr(static_cast<int>(a)), descriptors.ptr(static_cast<int>(b)), row_bytes);
    return c != 0 ? c < 0 : a < b;
  });
  LocalFeatures f;
  f.element = element;
  f.dims = dims;
  f.keypoints.reserve(order.size());
  for (size_t i : order) {
    const cv::KeyPoint& k = keypoints[i];
    Keypoint kp;
    kp.u = k.pt.x;
    kp.v = k.pt.y;
    kp.scale_px = k.size;
    kp.angle_deg = k.angle;
    kp.response = k.response;
    SetKeypointPosition(sample, &kp);
    f.keypoints.push_back(kp);
    const int row = static_cast<int>(i);
    if (element == DescriptorElement::kFloat) {
      const float* r = descriptors.ptr<float>(row);
      f.float_rows.insert(f.float_rows.end(), r, r + dims);
    } else {
      const uint8_t* r = descriptors.ptr<uint8_t>(row);
      f.binary_rows.insert(f.binary_rows.end(), r, r + dims);
    }
  }
  return f;
}

// One detector behind LocalFeatureDetector; P is one of the three OpenCV params structs or libsiftfast's.
template <class P>
class OpenCvFeatures final : public LocalFeatureDetector {
 public:
  explicit OpenCvFeatures(const P& params) : params_(params) {
    PB_CHECK(params_.Validate().ok()) << params_.Validate().message();
    std::tie(element_, dims_) = FormatOf(params_);
  }
  std::string Name() const override { return NameOf(params_); }
  nlohmann::json ParamsJson() const override { return params::ToJson(params_); }
  DescriptorElement element() const override { return element_; }
  int dims() const override { return dims_; }
  /// Stages: image, features.
  LocalFeatureResult Detect(const Sample& sample) const override {
    LocalFeatureResult result;
    ScopedStageTimer image_timer(&result.times, "image");
    Result<cv::Mat> grey = GreyImage(sample, Name());
    image_timer.Stop();
    if (!grey.ok()) {
      result.status = grey.status();
      return result;
    }
    ScopedStageTimer timer(&result.times, "features");
    try {
      std::vector<cv::KeyPoint> keypoints;
      cv::Mat descriptors;
      const Status detected = DetectAndCompute(params_, grey.value(), &keypoints, &descriptors);
      if (!detected.ok()) {
        result.status = detected;
        return result;
      }
      if (keypoints.empty()) {
        result.features = std::make_shared<const LocalFeatures>(LocalFeatures{element_, dims_, {}, {}, {}});
        return result;
      }
      PB_CHECK(descriptors.rows == static_cast<int>(keypoints.size()) && descriptors.cols == dims_ &&
               descriptors.isContinuous())
          << Name() << ": " << descriptors.rows << " x " << descriptors.cols << " descriptors for " << keypoints.size()
          << " keypoints";
      result.features =
          std::make_shared<const LocalFeatures>(CanonicalFeatures(sample, keypoints, descriptors, element_, dims_));
    } catch (const std::exception& e) {
      result.status = InternalError(Name() + ": sample \"" + sample.id + "\": OpenCV: " + e.what());
    }
    return result;
  }

 private:
  P params_;
  DescriptorElement element_ = DescriptorElement::kFloat;
  int dims_ = 0;
};

}  // namespace

Result<std::unique_ptr<LocalFeatureDetector>> CreateOpenCvSift(const nlohmann::json& j) {
  return params::CreateMethod<LocalFeatureDetector, OpenCvFeatures<OpenCvSiftParams>, OpenCvSiftParams>(j);
}
Result<std::unique_ptr<LocalFeatureDetector>> CreateOpenCvOrb(const nlohmann::json& j) {
  return params::CreateMethod<LocalFeatureDetector, OpenCvFeatures<OpenCvOrbParams>, OpenCvOrbParams>(j);
}
Result<std::unique_ptr<LocalFeatureDetector>> CreateOpenCvAkaze(const nlohmann::json& j) {
  return params::CreateMethod<LocalFeatureDetector, OpenCvFeatures<OpenCvAkazeParams>, OpenCvAkazeParams>(j);
}

Result<std::unique_ptr<LocalFeatureDetector>> CreateLibSiftFast(const nlohmann::json& j) {
  return params::CreateMethod<LocalFeatureDetector, OpenCvFeatures<LibSiftFastParams>, LibSiftFastParams>(j);
}

std::unique_ptr<LocalFeatureDetector> MakeOpenCvDetector(const OpenCvFeatureChoice& choice) {
  PB_CHECK(choice.Validate().ok()) << choice.Validate().message();
  switch (choice.features) {
    case OpenCvFeatureKind::kSift:
      return std::make_unique<OpenCvFeatures<OpenCvSiftParams>>(choice.sift);
    case OpenCvFeatureKind::kOrb:
      return std::make_unique<OpenCvFeatures<OpenCvOrbParams>>(choice.orb);
    case OpenCvFeatureKind::kAkaze:
      return std::make_unique<OpenCvFeatures<OpenCvAkazeParams>>(choice.akaze);
    case OpenCvFeatureKind::kLibSiftFast:
      return std::make_unique<OpenCvFeatures<LibSiftFastParams>>(choice.libsiftfast);
  }
  PB_CHECK(false) << "unknown OpenCvFeatureKind";
  return nullptr;
}

}  // namespace perceptbench
