// Internals of the "p05_normals" family (p05_normals.h): params, row schema and report.
#pragma once

#include <string>
#include <vector>

#include "experiments/evaluators/normal_metrics.h"
#include "experiments/families/kit/row_schema.h"
#include "experiments/families/p05_manhattan/p05_sequences.h"
#include "experiments/spec/experiment_spec.h"
#include "methods/p05_manhattan/normals.h"
#include "reports/result_model.h"

namespace perceptbench::experiments::p05fam {

enum class NormalKind { kIntegral, kKdTree, kFals };

/// One entry of `normal_methods`.
struct NormalMethodSpec {
  std::string name;                     // the rows' method label
  NormalKind kind = NormalKind::kIntegral;
  p05::NormalParams integral;           // kind integral: normals.h's defaults
  double radius_m = 0.2;                // kind kdtree: Fig. 3b's "kd-Trees 20cm"
  int window_px = 5;                    // kind fals: RgbdNormals' default window
};

struct P05NormalsParams {
  std::vector<odometry::SequenceSpec> sequences;
  P05Sensor sensor;
  std::vector<NormalMethodSpec> methods;
  NormalClassParams classes;            // normal_metrics.h's defaults
  double within_deg = 5.0;              // the paper's label threshold T (Sec. III-C): a normal within it labels right
  double label_deg = 5.0;               // "We use a threshold of 5 degree" (Sec. III-C)
};

Status ReadP05NormalsParams(const ExperimentSpec& spec, P05NormalsParams* p);

/// The pixel classes scored, as row keys.
inline const std::vector<std::pair<NormalPixelClass, const char*>>& ScoredClasses() {
  static const std::vector<std::pair<NormalPixelClass, const char*>> k = {
      {NormalPixelClass::kPlanar, "planar"}, {NormalPixelClass::kEdge, "edge"}, {NormalPixelClass::kBorder, "border"}};
  return k;
}

struct P05NormalsRows {
  P05NormalsRows();
  kit::RowSchema schema;
  kit::LabelField group;
  kit::ValueField frames, depth_pixels, estimated_pixels;
  // Per class: pixels, with an estimate, within within_deg, and the sum of errors (deg).
  kit::KeyedField<kit::ValueField> pixels, estimated, within, error_sum_deg;
  // Per class: pixels labelled as the truth labels them, given a label, labelled by the truth.
  kit::KeyedField<kit::ValueField> label_true_positive, label_predicted, label_truth;
  kit::TimingField normals_ms_per_frame;
};
const P05NormalsRows& NormalsRows();

std::vector<std::string> P05NormalsMetricNames(const P05NormalsParams& p);
Status AggregateP05NormalsRows(const std::vector<reports::ResultRow>& rows, const P05NormalsParams& p,
                               reports::ExperimentReport* report);

}  // namespace perceptbench::experiments::p05fam
