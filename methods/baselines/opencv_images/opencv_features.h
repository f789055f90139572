// Local feature baselines from OpenCV 4.6 features2d (issue 15): opencv_sift (Lowe 2004, 128 floats),
// opencv_orb (Rublee et al. 2011, 32 bytes) and opencv_akaze (Alcantarilla et al. 2013, MLDB 61 bytes); and
// libsiftfast (the SIFT of paper p07's code, 128 floats; libsiftfast.h), where it was found at build time.
// Every default is OpenCV's own (its create() defaults, which for SIFT are Lowe's Sec. 3-4 values).
// Keypoints are listed in a canonical order (v, u, scale, angle, response, then descriptor bytes), so
// the result does not depend on OpenCV's thread count. With depth and intrinsics in the sample each
// keypoint gets its camera-frame position (image_input.h SetKeypointPosition).
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <array>
#include <memory>
#include <utility>

#include "datasets/core/status.h"
#include "methods/api/local_features.h"

namespace perceptbench {

/// cv::SIFT::create's parameters.
/// cv::SIFT's descriptor storage: CV_32F floats (OpenCV's default) or CV_8U bytes. OpenCV rounds the
/// float descriptor to 0-255 too, so both hold the same values; bytes take a quarter of the memory.
enum class SiftDescriptorType { kFloat, kByte };
inline std::array<std::pair<SiftDescriptorType, const char*>, 2> EnumNames(SiftDescriptorType) {
  return {{{SiftDescriptorType::kFloat, "float"}, {SiftDescriptorType::kByte, "byte"}}};
}

struct OpenCvSiftParams {
  int max_features = 0;           // nfeatures: the strongest N keypoints, 0 = all (OpenCV default)
  int octave_layers = 3;          // nOctaveLayers, s of Lowe Sec. 3 (OpenCV default)
  double contrast_threshold = 0.04;  // contrastThreshold (OpenCV default; Lowe's 0.03 over s = 3 layers)
  double edge_threshold = 10.0;   // edgeThreshold, Lowe's r = 10 (Sec. 4.1)
  double sigma = 1.6;             // Lowe's sigma = 1.6 (Sec. 3.3)
  SiftDescriptorType descriptor_type = SiftDescriptorType::kFloat;  // descriptorType (OpenCV default CV_32F)

  Status Validate() const;
  template <class F>
  void VisitFields(F&& f) {
    f("max_features", max_features);
    f("octave_layers", octave_layers);
    f("contrast_threshold", contrast_threshold);
    f("edge_threshold", edge_threshold);
    f("sigma", sigma);
    f("descriptor_type", descriptor_type);
  }
};

/// cv::ORB::create's parameters (WTA_K 2, Harris score, patch size 31: OpenCV's defaults, fixed).
struct OpenCvOrbParams {
  int max_features = 500;     // nfeatures (OpenCV default)
  double scale_factor = 1.2;  // pyramid decimation ratio (OpenCV default)
  int levels = 8;             // nlevels (OpenCV default)
  int edge_threshold = 31;    // border without features, pixels (OpenCV default = patch size)
  int fast_threshold = 20;    // FAST threshold (OpenCV default)

  Status Validate() const;
  template <class F>
  void VisitFields(F&& f) {
    f("max_features", max_features);
    f("scale_factor", scale_factor);
    f("levels", levels);
    f("edge_threshold", edge_threshold);
    f("fast_threshold", fast_threshold);
  }
};

/// cv::AKAZE::create's parameters (MLDB descriptor, full size, 3 channels, PM_G2 diffusivity:
/// OpenCV's defaults, fixed).
struct OpenCvAkazeParams {
  double threshold = 0.001;  // detector response threshold (OpenCV default)
  int octaves = 4;           // nOctaves (OpenCV default)
  int octave_layers = 4;     // nOctaveLayers (OpenCV default)

  Status Validate() const;
  template <class F>
  void VisitFields(F&& f) {
    f("threshold", threshold);
    f("octaves", octaves);
    f("octave_layers", octave_layers);
  }
};

/// Which detector a method that owns one uses (opencv_bf_ratio's `features`): OpenCV's three, or
/// libsiftfast (libsiftfast.h), the SIFT of paper p07's code.
enum class OpenCvFeatureKind { kSift, kOrb, kAkaze, kLibSiftFast };
inline std::array<std::pair<OpenCvFeatureKind, const char*>, 4> EnumNames(OpenCvFeatureKind) {
  return {{{OpenCvFeatureKind::kSift, "sift"},
           {OpenCvFeatureKind::kOrb, "orb"},
           {OpenCvFeatureKind::kAkaze, "akaze"},
           {OpenCvFeatureKind::kLibSiftFast, "libsiftfast"}}};
}

/// libsiftfast's parameter (libsiftfast.h runs it).
struct LibSiftFastParams {
  int scales_per_octave = 3;  // GetKeypoints' nbScales: Lowe's s = 3 (2004, Sec. 3.2), the library's own program's default

  /// Also Unavailable when perceptbench was built without libsiftfast.
  Status Validate() const;
  template <class F>
  void VisitFields(F&& f) {
    f("scales_per_octave", scales_per_octave);
  }
};

/// The detectors' params and the choice among them, for methods that own a detector.
struct OpenCvFeatureChoice {
  OpenCvFeatureKind features = OpenCvFeatureKind::kSift;
  OpenCvSiftParams sift;
  OpenCvOrbParams orb;
  OpenCvAkazeParams akaze;
  LibSiftFastParams libsiftfast;

  /// Also Unavailable when `features` is libsiftfast and perceptbench was built without it.
  Status Validate() const;
  template <class F>
  void VisitFields(F&& f) {
    f("features", features);
    f("sift", sift);
    f("orb", orb);
    f("akaze", akaze);
    f("libsiftfast", libsiftfast);
  }
};

/// The registered factories ("opencv_sift", "opencv_orb", "opencv_akaze", "libsiftfast").
Result<std::unique_ptr<LocalFeatureDetector>> CreateOpenCvSift(const nlohmann::json& params);
Result<std::unique_ptr<LocalFeatureDetector>> CreateOpenCvOrb(const nlohmann::json& params);
Result<std::unique_ptr<LocalFeatureDetector>> CreateOpenCvAkaze(const nlohmann::json& params);
/// Unavailable when perceptbench was built without libsiftfast.
Result<std::unique_ptr<LocalFeatureDetector>> CreateLibSiftFast(const nlohmann::json& params);
/// True when perceptbench was built with libsiftfast (libsiftfast.h).
bool LibSiftFastAvailable();
/// The detector `choice` names, with its params. REQUIRES: choice.Validate().ok() (checked).
std::unique_ptr<LocalFeatureDetector> MakeOpenCvDetector(const OpenCvFeatureChoice& choice);

}  // namespace perceptbench
