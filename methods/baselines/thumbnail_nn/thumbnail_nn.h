// thumbnail_nn: the place-recognition baseline (issue 14). A global image descriptor, the frame's
// grey image shrunk to a thumbnail (the "tiny images" of Torralba, Fergus and Freeman, PAMI 2008,
// 32 x 32 there; 32 x 24 here to keep the Kinect's 4:3), made zero-mean and unit-norm so a global
// change of brightness or contrast (p11's revisits under changed lighting) leaves it unchanged;
// database entries ranked by the L2 distance to the query's thumbnail (score = -distance), an exact
// linear scan (deterministic; ties by id).
//
// Grey = (R + G + B) / 3; each thumbnail cell is the mean of the source pixels whose centres fall in
// it (an area average: the image must be at least as large as the thumbnail).
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "datasets/core/image.h"
#include "datasets/core/status.h"
#include "methods/api/place_recognizer.h"

namespace perceptbench {

struct ThumbnailNnParams {
  int width = 32;   // thumbnail columns (tiny images: 32)
  int height = 24;  // thumbnail rows (32 x 3 / 4)
  /// Subtract the mean and divide by the norm (false: raw grey levels 0..1, sensitive to lighting).
  bool normalize = true;

  Status Validate() const;
  template <class F>
  void VisitFields(F&& f) {
    f("width", width);
    f("height", height);
    f("normalize", normalize);
  }
};

/// The descriptor of one image (width x height values, row-major). Errors: an empty image, not 3
/// channels, or smaller than the thumbnail; a uniform image when normalising (no contrast to keep).
Result<std::vector<float>> GreyThumbnail(const RgbImage& rgb, const ThumbnailNnParams& params);

class ThumbnailNn final : public PlaceRecognizer {
 public:
  static constexpr const char* kName = "thumbnail_nn";
  static Result<std::unique_ptr<PlaceRecognizer>> Create(const nlohmann::json& params);
  /// REQUIRES: params.Validate().ok() (checked).
  explicit ThumbnailNn(const ThumbnailNnParams& params);

  std::string Name() const override { return kName; }
  nlohmann::json ParamsJson() const override;
  Status Begin(const PlaceRecognitionSetup& setup) override;
  /// Needs frame.rgb.
  Status AddDatabase(const SequenceFrame& frame, const std::string& id) override;
  /// Stages "descriptor", "search"; every database entry ranked.
  PlaceQueryResult Query(const SequenceFrame& frame) override;

 private:
  ThumbnailNnParams params_;
  bool begun_ = false;
  std::map<std::string, std::vector<float>> database_;  // id -> thumbnail
};

}  // namespace perceptbench
