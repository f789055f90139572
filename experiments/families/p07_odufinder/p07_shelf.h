// Task family "p07_shelf" (paper p07, ODUfinder, Sec. V-C and VII-B, Fig. 7): recognition of
// products on a shelf against the catalogue ("Mode B": the whole camera image is the region, the
// keypoint over-segmentation finds the objects). The catalogue is built once per experiment
// (p07_database.h BuildDatabase: one framed photo per product) and every method trains its tree on
// the same features. A trial is one target product of the catalogue on a shelf: its neighbours (other
// catalogue products) stand beside it, bottoms aligned, fronts facing the catalogue's camera, and a
// plain grey board may hide part of it; the camera looks at the target from a seeded distance, yaw
// and elevation. Every condition of the file (neighbours beside the target, share of the target's
// width the board covers) is rendered from the same camera with the same products, and every method
// queries each render. Per (trial, method) row and condition: the target's rank among the labels
// with evidence (top-1 / 5 / 10), whether the top-1 is of the target's family (catalogue products
// in families of flavours, datasets/textures flavours_per_family; Fig. 7's juices), how many of the products in view are in the top n (n = products in
// view), the target's visible share (mask pixels with the board / without it) and the SIFT keypoints
// on the target (what the paper's 40-100 px products lacked in p07_table2).
//
// Experiment keys (besides the common ones):
//   camera: {width, height}
//   catalogue: {products, views, frame_fill, background_grey}   as a p07_database database block
//   methods: [{name: p07_odufinder, label, params}]
//   shelf: {targets, distance_min_m, distance_max_m, yaw_max_deg, elevation_max_deg, gap_m,
//           background_grey}
//   conditions: [{name, neighbours, occlusion, camera_effects, resolution_scale}]   camera_effects: the
//            shelf photo's defocus / motion blur, exposure (light change), sensor noise, JPEG
//            (renderers/sensors/camera_effects.h keys, seeded per view); resolution_scale in (0, 1]:
//            the photo downsampled by this factor (cv::INTER_AREA) before it is queried (low resolution)
//   compare: {fused: <label>, single: <label>, family: <condition>}   (optional) the claims' methods;
//            family: the condition where the fused method's family top-1 is compared with its top-1
//   cluster_purity: true      (optional) the over-segmentation's clusters against the true masks: per
//            condition and method, purity (keypoints of a queried cluster on its majority product /
//            its keypoints, pooled), merged clusters (p07_cluster_purity.h)
//            and products covered (products in view that are the majority of a queried cluster of
//            purity >= kCoveredPurity)
//   visible_fraction_bins: [[low, high], ...]   (optional) top-1 per method over every condition's
//            views binned by the target's visible share (low < share <= high; the first bin's low
//            is inclusive)
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "experiments/families/kit/row_schema.h"
#include "experiments/families/p07_odufinder/p07_database.h"
#include "experiments/runner/task_family.h"
#include "renderers/sensors/camera_effects.h"

namespace perceptbench::experiments::p07 {

struct ShelfCondition {
  std::string name;
  int neighbours = 0;      // catalogue products beside the target, alternating right and left
  double occlusion = 0.0;  // share of the target's width the board covers, from its right edge, [0, 0.9]
  CameraEffectsParams effects;   // after rendering (defaults: none)
  double resolution_scale = 1.0;  // the queried photo's size / the rendered one's
};

struct ShelfParams {
  int width = 640, height = 480;
  DatabaseSpec catalogue;  // name "catalogue"; its methods are the file's methods
  int targets = 100;       // shelf views: targets evenly spread over the catalogue (EvenlySpread)
  // Camera to the target's centre, metres: hand-held shelf photos (issue 22: 0.4-1.5 m), kept where a
  // product spans enough pixels for SIFT (the file's comment gives the keypoint counts measured).
  double distance_min_m = 0.5, distance_max_m = 0.9;
  double yaw_max_deg = 30.0;        // |yaw| off the catalogue's frontal view (issue 22: +-30 degrees)
  double elevation_max_deg = 15.0;  // camera elevation drawn in [0, this]
  double gap_m = 0.01;              // between neighbouring products
  double background_grey = 0.5;
  std::vector<ShelfCondition> conditions;
  std::string fused_label, single_label;  // compare: the claims' methods ("" = no claims)
  std::string family_condition;           // compare.family: the condition of the family claim ("" = none)
  bool cluster_purity = false;
  std::vector<std::pair<double, double>> visible_bins;
};


Status ReadShelfParams(const ExperimentSpec& spec, const Registries& registries, ShelfParams* p);

struct ShelfRows {
  ShelfRows();
  kit::RowSchema schema;
  kit::LabelField method_name, target, neighbours;
  kit::ValueField distance_m, yaw_deg;
  // Per condition ("<prefix><condition name>").
  kit::KeyedField<kit::ValueField> rank, family_top1, found, in_view, visible, target_keypoints, keypoints, clusters;
  // The clusters against the true masks (cluster_purity): keypoints in queried clusters, those on
  // their cluster's majority product, merged clusters, products covered.
  kit::KeyedField<kit::ValueField> clustered_keypoints, majority_keypoints, merged_clusters, covered_products;
  kit::TimingField query;  // every condition's query
};
const ShelfRows& ShRows();

std::vector<std::string> ShelfMetricNames(const ShelfParams& p);
Status AggregateShelfRows(const std::vector<reports::ResultRow>& rows, const ShelfParams& p,
                          reports::ExperimentReport* report);

}  // namespace perceptbench::experiments::p07

namespace perceptbench::experiments {
Result<std::unique_ptr<PlannedExperiment>> PlanP07Shelf(const ExperimentSpec& spec, const FamilyContext& context);
}
