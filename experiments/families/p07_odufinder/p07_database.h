// Task family "p07_database" (paper p07, ODUfinder, Sec. V-B, VI, VII-A, Table I): how a database is
// built and what it costs. A trial is one (database, method) pair of the experiment file: the
// database's products (datasets/textures, MakeProduct: one textured model per thread at a time, so a
// 3500-image catalogue never holds more than a few) are rendered from its views, each framed like a
// catalogue photo (retrieval_family.h FramedPoses) on a uniform background; cv::SIFT runs on every
// image (timed: Table I's SIFT share) and on the query renders of some objects from other views
// (timed: a query's SIFT). The database is built once for all the trials that use it with the same
// detector. Then the method's vocabulary tree is trained on the descriptors and the documents and
// idf weights are added (timed apart: k-means, then the index), and the queries are recognised one
// by one (QueryFeatures: clustering, quantisation and find timed apart, Table I's "cluster query
// time").
//
// Sec. VI's claim that a few new objects need no tree rebuild: with `adding: add_without_rebuild`
// the tree is trained without the database's `added_objects` objects, whose images are then added
// to the unchanged tree (AddDocumentFeatures: quantised, indexed, idf recomputed; timed); with
// `adding: all_at_once` (the rebuild) the tree is trained on every image. Both query the same
// renders, so the added objects' top-1 is compared on the same queries.
//
// Experiment keys (besides the common ones):
//   camera: {width, height}                      every render (Kinect v1 field of view at that size)
//   databases: {<name>: {products: {categories, instances_per_category}, views: <views block>,
//                frame_fill, background_grey, added_objects, query_objects,
//                methods: [{name: p07_odufinder, label, params, adding}]}, ...}   (a map, so that the
//                size blocks can override one key of one database)
//   databases.<name>.photos: {dir: <folder>, queries: <folder>, max_side_px: N}   (instead of products, views,
//                frame_fill, background_grey, query_objects) the user's own photos, one sub-folder per
//                object (p07_photo_database.h); folders absolute or relative to the data root; queries
//                optional (no queries: no top-1 / top-5)
//   queries: {views: <views block>, frame_fill, background_grey}
//   speed_goals: [{quantity, metric, at_most, unit}]   (optional) goals beside our metrics
// Objects are in library order (category-major); added_objects and query_objects pick objects evenly
// spread over that order (EvenlySpread); every added object is queried.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "datasets/core/rendered_view.h"
#include "datasets/core/stop_token.h"
#include "datasets/textures/product_texture.h"
#include "experiments/families/kit/row_schema.h"
#include "experiments/families/method_specs.h"
#include "experiments/runner/task_family.h"
#include "methods/api/local_features.h"
#include "methods/p07_odufinder/odufinder.h"
#include "renderers/views/view_sampling.h"

namespace perceptbench::experiments::p07 {

// The method (perceptbench::p07, methods/p07_odufinder) under the family's namespace name.
using perceptbench::p07::OduFinder;
using perceptbench::p07::OduQueryDetail;

/// How a method's database gets its documents.
enum class Adding {
  kAllAtOnce,          // the tree trained on every database image (Table I; a rebuild after adding)
  kAddWithoutRebuild,  // the tree trained without the added objects, their images added afterwards
};
inline std::array<std::pair<Adding, const char*>, 2> EnumNames(Adding) {
  return {{{Adding::kAllAtOnce, "all_at_once"}, {Adding::kAddWithoutRebuild, "add_without_rebuild"}}};
}

struct DatabaseMethod {
  MethodSpec spec;  // a p07_odufinder
  Adding adding = Adding::kAllAtOnce;
};

struct PhotoFolder;  // p07_photo_database.h

/// One database of the file (a Table I row).
struct DatabaseSpec {
  std::string name;                       // its key under databases:
  // photos: the user's photo folders (the products and their views are then unused); null: rendered.
  std::shared_ptr<const PhotoFolder> photos, photo_queries;
  // Photos whose longer side is above this many pixels are downscaled to it first (0: as they are).
  // Eq. 1's radii are in pixels of the paper's 640 x 480 images.
  int photo_max_side_px = 0;
  textures::ProductLibrarySpec products;  // seed = the experiment seed
  ViewSamplingParams views;               // per product; yaw_ring count 1 = one frontal photo
  // The share of the image's shorter side the product's bounding sphere spans (FramedPoses); 0.9
  // frames a product like a web-shop photo (a choice made before any run, as p07_table2's database).
  double frame_fill = 0.9;
  double background_grey = 1.0;  // [0, 1]; 1 = the white background of catalogue photos (issue 22)
  int added_objects = 0;         // objects added after training by add_without_rebuild methods
  int query_objects = 0;         // objects queried besides the added ones (0 = every object)
  std::vector<DatabaseMethod> methods;
};

/// The query renders: every queried object alone, from these views, framed and on this background.
struct QuerySpec {
  ViewSamplingParams views;
  double frame_fill = 0.6;       // a product a little smaller than in the database photos (a choice)
  double background_grey = 0.5;  // a mid-grey background unlike the database's (a domain gap)
};

/// A speed goal of issue 22 shown beside our metric (not a paper number: the paper's are in `paper:`).
struct SpeedGoal {
  std::string quantity, metric, unit;
  double at_most = 0.0;
};

struct DatabaseParams {
  int width = 640, height = 480;  // the paper's camera (640 x 480, [ref-code] narrow-stereo camera)
  std::vector<DatabaseSpec> databases;
  QuerySpec queries;
  std::vector<SpeedGoal> speed_goals;
};

Status ReadDatabaseParams(const ExperimentSpec& spec, const Registries& registries, DatabaseParams* p);
/// A database block's image keys (products, views, frame_fill, background_grey, added_objects,
/// query_objects; products.seed = `seed`); the name and methods are the caller's.
Status ReadDatabaseImages(const ConfigNode& node, uint64_t seed, DatabaseSpec* db);
/// A `methods:` list of p07_odufinder entries with their `adding` key into db->methods (read after
/// db->added_objects: add_without_rebuild needs some).
Status ReadOduMethods(const ConfigNode& methods, const Registries& registries, DatabaseSpec* db);

/// `count` of `n` indices spread evenly (index i is picked when floor((i + 1) count / n) > floor(i
/// count / n)); every index when count <= 0 or count >= n.
std::vector<bool> EvenlySpread(int n, int count);

/// A query render of one database object, described (the image itself is not kept).
struct QueryImage {
  std::string id;      // the render's sample id
  std::string label;   // the object's id
  bool added = false;  // the object is one of the database's added_objects
  std::shared_ptr<const LocalFeatures> features;
  double sift_ms = 0;  // the detector on this render
};

/// A database rendered and described: every image's features (library order) and the query renders.
struct BuiltDatabase {
  std::vector<OduFinder::Document> documents;
  std::vector<bool> document_added;  // per document: its object is an added one
  std::vector<QueryImage> queries;
  int objects = 0, added_objects = 0;
  double features = 0;   // keypoints over every document
  double render_ms = 0;  // making (texturing) and rendering the products, and the query renders (summed over threads)
  double sift_ms = 0;    // `detector` over every database image (summed over threads)
  std::vector<std::string> skipped;  // photo databases: the images left out, each "<file>: <reason>"
};

/// The render options of the family's images: RGB under the default light on a uniform grey.
RenderOptions OnBackground(double grey);

/// Renders `db`'s products from its framed views (one textured model at a time, a fresh renderer every
/// few dozen products) and describes each image with `detector`; with `queries`, also renders and
/// describes every added object and the query_objects from the query views (sample seeds from
/// `seed`). Products are built on the calling thread and on helper threads the run's budget grants
/// (the result does not depend on how many). Stops on `stop`.
Result<BuiltDatabase> BuildDatabase(const DatabaseSpec& db, const QuerySpec* queries, int width, int height,
                                    const LocalFeatureDetector& detector, const StopToken& stop, uint64_t seed);

struct DatabaseRows {
  DatabaseRows();
  kit::RowSchema schema;
  kit::LabelField database, method_name, adding;
  kit::ValueField objects, images, features, leaves, added_objects, added_images, queries, query_keypoints,
      clusters_queried, top1, top5, queries_added, top1_added, queries_old, top1_old, skipped_images;
  kit::TimingField render, sift, tree, index, add, query_sift, query_clustering, query_quantise, query_find;
};
const DatabaseRows& DbRows();

std::vector<std::string> DatabaseMetricNames(const DatabaseParams& p);
Status AggregateDatabaseRows(const std::vector<reports::ResultRow>& rows, const DatabaseParams& p,
                             reports::ExperimentReport* report);

}  // namespace perceptbench::experiments::p07

namespace perceptbench::experiments {
Result<std::unique_ptr<PlannedExperiment>> PlanP07Database(const ExperimentSpec& spec, const FamilyContext& context);
}
