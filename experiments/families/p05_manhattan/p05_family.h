// Internals of the "p05_manhattan" family (p05_manhattan.h): params, row schema and report, shared by
// the params reader (p05_params.cpp), the trials (p05_manhattan.cpp) and the report (p05_aggregate.cpp).
#pragma once

#include <string>
#include <vector>

#include "experiments/families/kit/row_schema.h"
#include "experiments/families/sequence_odometry/odometry_family.h"
#include "experiments/spec/experiment_spec.h"
#include "methods/p05_manhattan/manhattan_msac.h"
#include "methods/p05_manhattan/normals.h"
#include "reports/result_model.h"

namespace perceptbench::experiments::p05fam {

struct P05Params {
  std::vector<odometry::SequenceSpec> sequences;
  int frame_step = 4;             // paper Sec. IV: "every 4th frame" of the 25 fps stream is processed
  int width = 640, height = 480;  // Kinect v1 native resolution (the paper's sensor)
  bool kinect_noise = true;       // the Nguyen 2012 model (renderers/sensors/kinect_model.h)
  // Issue 21: the Kinect model's 4 m cutoff raised to 7 m, so the far, noisy returns whose normals
  // the paper calls bogus at 5 m reach the estimator.
  double max_range_m = 7.0;
  p05::NormalParams normals;      // PCL's defaults (the paper gives none; normals.h)
  p05::ScoringParams scoring;     // T = 5 deg, multiplier 10 (paper Sec. III-A)
  double min_n2_norm_m = 0.01;    // ManhattanMsacParams' default (methods/p05_manhattan/README.md)
  int min_valid_pixels = 300;     // ManhattanMsacParams' default: fewer valid normals fail the frame
  std::vector<int> budgets;       // Fig. 8's x axis
  std::vector<p05::Scorer> scorers;
  int seeds = 5;                  // issue 21: 5 seeds
  // Issue 21's "share <= 2 deg": 2 degrees is where the paper reads off each scorer's budget.
  double share_deg = 2.0;
};

/// Reads and validates the family's keys; every sequence is planned so bad input fails before any
/// work. Errors name file:line:col.
Status ReadP05Params(const ExperimentSpec& spec, P05Params* p);

/// The scorer's stable name ("ransac", "msac", "variant"): the rows' method label.
std::string ScorerName(p05::Scorer s);
/// "00512": a budget as the 5-digit key suffix of the per-budget columns (sorted in key order).
std::string BudgetKey(int budget);

/// Every column of the family's rows.
struct P05Rows {
  P05Rows();
  kit::RowSchema schema;
  kit::LabelField group;
  kit::ValueField frames, failed_frames, samples, valid_pixels;
  kit::KeyedField<kit::ValueField> error_deg, roll_deg, pitch_deg, yaw_deg, share, found;
  kit::TimingField normals_ms_per_frame, sampling_ms_per_frame;
};
const P05Rows& Rows();

std::vector<std::string> P05MetricNames(const P05Params& p);
Status AggregateP05Rows(const std::vector<reports::ResultRow>& rows, const P05Params& p,
                        reports::ExperimentReport* report);

}  // namespace perceptbench::experiments::p05fam
