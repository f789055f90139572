// Internals of family p15_novel_views (paper p15 Sec. VI-C3, Table III; see p15_families.h): its
// params (p15_novel_params.cpp), the rendered and segmented scene views (p15_novel_scene.cpp), its row
// columns and its report (p15_novel_report.cpp), shared with the planner (p15_novel_views.cpp).
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "datasets/core/rendered_view.h"
#include "experiments/families/kit/row_schema.h"
#include "experiments/families/p15_vosch/p15_common.h"
#include "experiments/families/p15_vosch/p15_database.h"
#include "experiments/families/p15_vosch/p15_rows.h"
#include "experiments/runner/worker_context.h"
#include "experiments/spec/experiment_spec.h"
#include "methods/common/tabletop_segmentation.h"

namespace perceptbench::experiments::p15 {

struct Lighting {
  Eigen::Vector3f direction_cam = RenderOptions().light_dir_cam;  // from the light towards the scene
  float ambient = RenderOptions().ambient;
  float colour[3] = {1.f, 1.f, 1.f};  // light colour, linear multipliers
  float intensity = 1.f;
};

struct Condition {
  std::string name;                  // snake_case, in trial ids
  std::string label;                 // the paper's row, e.g. "(a) texture"
  std::vector<std::string> objects;  // database ids
  bool upright = true;               // false: a random stable resting face ("arbitrary rotations")
  Lighting lighting;
  // Whose random streams lay out the scene and draw the sensor noise (YAML "scene_of": another
  // condition's name; default its own). A control condition that names the condition it controls
  // sees the same objects in the same poses with the same noise and differs only in what it sets
  // (e.g. the lighting). Not in the paper.
  std::string scene_of;
};

struct Viewpoint {
  double azimuth_deg = 0;   // around the table centre, from world +x
  double height_m = 1.4;    // eye above the floor (robot head: 1.2-1.6 m)
  double distance_m = 0.9;  // horizontal distance to the table centre
};

/// The table-top segmentation of p15's views (the paper gives no values; all are choices).
TabletopSegmentationParams P15Tabletop();

struct SegmentationParams {
  TabletopSegmentationParams tabletop = P15Tabletop();
  // An object with fewer visible pixels than this (at 640 x 480; scaled with the image area) is not a
  // test view: the paper tested objects it could see. Such trials are skipped, not counted. A choice.
  int min_visible_pixels = 300;
};

struct NovelParams {
  DatabaseSpec database;
  TurntableSpec turntable;  // the training acquisition (as Table II)
  std::vector<Condition> conditions;
  std::vector<Viewpoint> viewpoints = {{0, 1.4, 0.9}, {125, 1.25, 1.0}, {235, 1.55, 0.8}};
  int width = 640, height = 480;
  std::string noise = "kinect";
  std::string rgb_noise = "none";  // as TurntableSpec::rgb_noise, applied after the condition's light
  SegmentationParams segmentation;
  // Voxelise each training view and test cluster once for all methods (p15_descriptor_cache.h).
  bool descriptor_cache = true;
  // Labels of the entry per (descriptor, classifier) that is fixed in advance (reported beside the
  // paper's best-c-on-the-test-data selection, table3_fixed_c); a group of one entry is its own.
  std::vector<std::string> fixed_entries;
  std::vector<MethodEntry> methods;
};

/// Reads and validates the family's keys; every method is created once. Errors name file:line:col.
Status ReadNovelParams(const ExperimentSpec& spec, const Registries& registries, NovelParams* p);

/// The segmented clusters of one scene view: database object id -> its cluster.
struct SegmentedView {
  Status status;
  std::map<std::string, Cloud::Ptr> clusters;
  std::map<std::string, int> visible_pixels;  // per object, in the mask
  int num_clusters = 0;
};

/// What a scene view is made from.
struct SceneInput {
  const NovelParams* params;
  const std::vector<DatabaseObject>* objects;
  uint64_t seed;  // the experiment seed
};

/// Condition `c` seen from viewpoint `v`: the table-top scene (MakeTabletopScene, seeded by the
/// condition's scene_of), rendered with the condition's lighting and Kinect noise, segmented (dominant
/// plane, points above it, Euclidean clusters: methods/common/tabletop_segmentation.h); each cluster's
/// truth is the object whose mask covers most (> 50 %) of its points, and each object keeps its largest.
SegmentedView MakeSegmentedView(WorkerContext& context, const SceneInput& in, size_t c, size_t v);

/// Every column of the family's rows.
struct NovelRows {
  NovelRows();
  kit::RowSchema schema;
  kit::ClassifiedFields common;
  EntryFields entry;
  kit::LabelField condition;  // the condition's name
};

/// The family's row fields (built once).
const NovelRows& Rows();

/// What the report is built from besides the rows.
struct NovelReportInput {
  const ExperimentSpec* spec;
  const NovelParams* params;
  const std::vector<DatabaseObject>* objects;
  const std::vector<std::string>* notes;  // database notes (absent YCB meshes)
};

/// Every metric name AggregateNovelViews reports (PlannedExperiment::MetricNames).
std::vector<std::string> NovelMetricNames(const NovelParams& params);

/// Table III (best c per cell, fixed c, cell by cell against the paper), its claims, per-entry
/// metrics and confusion matrices, the segmentation rate and the database notes.
Status AggregateNovelViews(const std::vector<reports::ResultRow>& rows, const NovelReportInput& in,
                           reports::ExperimentReport* report);

}  // namespace perceptbench::experiments::p15
