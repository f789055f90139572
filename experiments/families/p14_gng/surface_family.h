// Internals of the "surface_reconstruction" family (surface_reconstruction.h): its params, its row
// schema and its aggregation, shared by the planner (surface_reconstruction.cpp), the params reader
// (surface_params.cpp) and the report (surface_aggregate.cpp).
#pragma once

#include <memory>
#include <set>
#include <string>
#include <vector>

#include "datasets/mesh_folder/mesh_folder.h"
#include "experiments/evaluators/surface_metrics.h"
#include "experiments/families/kit/row_schema.h"
#include "experiments/families/method_specs.h"
#include "experiments/spec/experiment_spec.h"
#include "renderers/views/graph_picture.h"
#include "renderers/views/view_sampling.h"

namespace perceptbench {
struct Registries;
}

namespace perceptbench::experiments::p14 {

/// The method label of the row that scores the input cloud itself (ground_truth.score_input).
inline constexpr const char* kInputLabel = "input_points";

struct SurfaceParams {
  std::vector<std::string> categories;
  int instances_per_category = 10;  // procedural; p14 Sec. IV-A: 10 instances per category
  // dataset kind mesh_folder: the user's models; instance v of category c is folder->models[by_category[c][v]]
  // (a category's models in id order). Null for kind procedural.
  std::shared_ptr<const MeshFolder> folder;
  std::vector<std::vector<size_t>> by_category;
  ViewSamplingParams view;          // instance v uses pose v % view.count
  int width = 640, height = 480;    // Kinect v1 native resolution
  int max_points = 1000;            // p14 Sec. IV-A: "not more than 1000 points"
  std::string noise = "kinect";     // none | kinect | gaussian
  double gaussian_sigma_mm = 1.0;
  std::vector<double> added_sigma_mm;  // empty = no dimension (0)
  std::vector<int> trace_epochs;  // 1-based epochs at which traces are recorded
  bool ground_truth = false;
  bool score_input = false;               // also score the input points themselves (row "input_points")
  evaluators::SurfaceScoreOptions score;  // ground truth (experiments/evaluators/surface_metrics.h)
  std::set<std::string> picture_methods;
  GraphPictureOptions picture;
  bool picture_points = true;
  std::vector<MethodSpec> methods;
};

/// Reads and validates the family's keys; every method is created once so a bad param fails before
/// any work. Errors name file:line:col.
Status ReadSurfaceParams(const ExperimentSpec& spec, const Registries& registries, SurfaceParams* p);

/// Trace names the methods report (SurfaceReconstructor::traces) that rows record.
inline const std::vector<std::string>& TraceNames() {
  static const std::vector<std::string> kNames = {"eps_g", "num_nodes", "num_edges"};
  return kNames;
}

/// "eps_g@e010": the trace `trace` at 1-based `epoch`.
std::string EpochKey(const std::string& trace, int epoch);

/// Every column of the family's rows.
struct SurfaceRows {
  SurfaceRows();
  kit::RowSchema schema;
  kit::LabelField method_name, category, model, group, picture;
  kit::ValueField points, added_sigma_mm, nodes, edges, triangles, eps_mm, eps_rel, epochs;
  std::vector<kit::ValueField> trace_final;                // "<trace>_final", one per TraceNames()
  std::vector<kit::KeyedField<kit::ValueField>> trace_at;  // "<trace>@e<epoch>"
  // Ground truth (surface_metrics.h), millimetres unless stated.
  kit::ValueField accuracy_mm, accuracy_max_mm, completeness_mm, completeness_max_mm, chamfer_mm, hausdorff_mm,
      coverage, radius_ratio, min_angle_deg, skinny_fraction;
  kit::TimingField reconstruct;
  kit::KeyedField<kit::TimingField> stage;  // "stage.<name>": the method's own stage times
};

/// The family's row fields (built once).
const SurfaceRows& Rows();

/// What the report is built from besides the rows.
struct SurfaceReportInput {
  const SurfaceParams* params;
  const std::vector<MethodSpec>* row_methods;  // params->methods (+ the input_points row)
  const std::vector<std::string>* groups;      // distinct trial groups in plan order
};

/// Every metric name AggregateSurfaceRows reports (PlannedExperiment::MetricNames).
std::vector<std::string> SurfaceMetricNames(const SurfaceReportInput& in);

/// Metrics, the summary table, trace and noise charts and the pictures (p14 Figs. 3, 5, 6).
Status AggregateSurfaceRows(const std::vector<reports::ResultRow>& rows, const SurfaceReportInput& in,
                            reports::ExperimentReport* report);

}  // namespace perceptbench::experiments::p14
