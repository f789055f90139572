// Internals of the "p05_manhattan" family (p05_manhattan.h): params, row schema and report, shared by
// the params reader (p05_params.cpp), the trials (p05_manhattan.cpp) and the report (p05_aggregate.cpp).
#pragma once

#include <string>
#include <vector>

#include "experiments/families/kit/row_schema.h"
#include "experiments/families/p05_manhattan/p05_sequences.h"
#include "datasets/worlds/clutter_boxes.h"
#include "experiments/spec/experiment_spec.h"
#include "methods/p05_manhattan/manhattan_msac.h"
#include "methods/p05_manhattan/normals.h"
#include "reports/result_model.h"

namespace perceptbench::experiments::p05fam {

/// The `clutter:` block: one off-axis box per processed frame (worlds::PlaceOffAxisBox), the case
/// the paper's variant is for (Sec. III-B: "favor the dominant system rather than a valid random one
/// as long the dominant one is also the largest one in the data").
struct ClutterParams {
  bool enabled = false;       // the block is present
  double box_share = 0.0;     // target share of the image the box's silhouette covers; 0 = no box
  worlds::OffAxisBoxParams box;
};

struct P05Params {
  std::vector<odometry::SequenceSpec> sequences;
  P05Sensor sensor;
  p05::NormalParams normals;      // PCL's defaults (the paper gives none; normals.h)
  p05::ScoringParams scoring;     // T = 5 deg, multiplier 10 (paper Sec. III-A)
  double min_n2_norm_m = 0.01;    // ManhattanMsacParams' default (methods/p05_manhattan/README.md)
  int min_valid_pixels = 300;     // ManhattanMsacParams' default: fewer valid normals fail the frame
  std::vector<int> budgets;       // Fig. 8's x axis
  std::vector<p05::Scorer> scorers;
  int seeds = 5;                  // issue 21: 5 seeds
  // Issue 21's "share <= 2 deg": 2 degrees is where the paper reads off each scorer's budget.
  double share_deg = 2.0;
  ClutterParams clutter;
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
  // Quasi-Manhattan tours only: processed frames with no wall in view (no dominant frame; not scored).
  kit::ValueField no_wall_frames;
  kit::KeyedField<kit::ValueField> error_deg, roll_deg, pitch_deg, yaw_deg, share, found;
  // With `clutter:` only: frames given a box, frames no box fitted (not scored), the box's mean share
  // of the image (rendered mask) and of the scored normals, and per budget the samples whose estimate
  // is nearer the box's frame than the room's (count, to decide claims on).
  kit::ValueField box_frames, unplaced_frames, box_pixel_share, box_normal_share, box_side_m;
  kit::KeyedField<kit::ValueField> locked_box, locked_box_count;
  kit::TimingField normals_ms_per_frame, sampling_ms_per_frame;
};
const P05Rows& Rows();

std::vector<std::string> P05MetricNames(const P05Params& p);
Status AggregateP05Rows(const std::vector<reports::ResultRow>& rows, const P05Params& p,
                        reports::ExperimentReport* report);

}  // namespace perceptbench::experiments::p05fam
