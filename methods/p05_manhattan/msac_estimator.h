// p05_manhattan_msac: the registered ManhattanEstimator of p05 Sec. III-A/B. Random-sample hypotheses
// (manhattan_msac.h) scored by RANSAC, MSAC or the paper's variant over every valid pixel, a fixed
// budget of draws, the best fixed among its 24 symmetric forms (StableAxes), then every pixel
// labelled X, Y, Z or None at 5 degrees after de-rotation.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <memory>
#include <string>

#include "datasets/core/status.h"
#include "methods/api/manhattan_estimator.h"
#include "methods/p05_manhattan/manhattan_msac.h"

namespace perceptbench::p05 {

struct ManhattanMsacParams {
  Scorer scorer = Scorer::kVariant;  // the paper's method; ransac and msac are its Fig. 8 baselines
  int budget = 192;                  // draws per frame: the paper's timed system (Sec. IV, 305 ms)
  double threshold_deg = 5.0;        // T (Sec. III-A)
  double outlier_multiplier = 10.0;  // the variant's outlier cost in units of T ("10 times"); >= 1
  double label_threshold_deg = 5.0;  // Sec. III-B: a pixel within 5 degrees of an axis gets its label
  /// Not in the paper: a draw whose |N2| (B2 - B1 without its component along a) is shorter is
  /// rejected. 1 cm is the Kinect's depth noise at ~3 m: a shorter difference is noise, not a direction.
  double min_n2_norm_m = 0.01;
  /// Not in the paper: fewer valid pixels fail the frame. 300 = 0.1 % of 640 x 480, a tenth of the
  /// paper's "1 % on the second axis is enough" (text claims), so any frame the claim covers passes.
  int min_valid_pixels = 300;

  Status Validate() const;
  ScoringParams Scoring() const { return {threshold_deg, outlier_multiplier}; }
  template <class F>
  void VisitFields(F&& f) {
    f("scorer", scorer);
    f("budget", budget);
    f("threshold_deg", threshold_deg);
    f("outlier_multiplier", outlier_multiplier);
    f("label_threshold_deg", label_threshold_deg);
    f("min_n2_norm_m", min_n2_norm_m);
    f("min_valid_pixels", min_valid_pixels);
  }
};

class ManhattanMsacEstimator final : public ManhattanEstimator {
 public:
  static constexpr const char* kName = "p05_manhattan_msac";
  static Result<std::unique_ptr<ManhattanEstimator>> Create(const nlohmann::json& params);
  /// REQUIRES: params.Validate().ok() (checked).
  explicit ManhattanMsacEstimator(const ManhattanMsacParams& params);

  std::string Name() const override { return kName; }
  nlohmann::json ParamsJson() const override;
  /// Stages "collect", "hypotheses", "labels"; diagnostics "valid_pixels", "inliers", "cost".
  ManhattanResult Estimate(const OrientedGrid& grid, const ManhattanPrior& prior) const override;

 private:
  ManhattanMsacParams params_;
};

}  // namespace perceptbench::p05
