// Internals of the "image_retrieval" family (textured_retrieval.h): its params, its row schema, the
// lazily trained database and the report, shared by the planner (textured_retrieval.cpp), the params
// reader (retrieval_params.cpp), the database (retrieval_database.cpp) and the report
// (retrieval_aggregate.cpp).
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "datasets/core/rendered_view.h"
#include "datasets/mesh_folder/mesh_folder.h"
#include "datasets/textures/product_texture.h"
#include "experiments/families/kit/row_schema.h"
#include "experiments/families/method_specs.h"
#include "experiments/spec/experiment_spec.h"
#include "methods/api/extraction_cache.h"
#include "methods/api/image_retriever.h"
#include "methods/api/local_features.h"
#include "renderers/sensors/camera_effects.h"
#include "renderers/views/view_sampling.h"

namespace perceptbench {
struct Registries;
}

namespace perceptbench::experiments {
class WorkerContext;
}

namespace perceptbench::experiments::retrieval {

/// How query images are taken: the camera effects after rendering and the lighting of the render.
struct QueryCondition {
  CameraEffectsParams effects;
  LightingParams lighting;
};

/// One object of the library: its category and id (the right answer to its queries).
struct RetrievalObject {
  std::string category, id;
};

struct RetrievalParams {
  textures::ProductLibrarySpec library;  // kind product_textures: the objects (library.seed = the experiment seed)
  std::shared_ptr<const MeshFolder> folder;  // kind mesh_folder: the user's (textured) models; else null
  std::vector<RetrievalObject> objects;      // every object in library order (category-major / folder id order)
  std::vector<std::string> categories;       // distinct categories of `objects`, in order
  ViewSamplingParams database_views;     // every object's database images
  // > 0: each object's database cameras move along their viewing rays until its bounding sphere spans
  // this share of the image's shorter side (a catalogue photo); 0: at database_views.radius_m.
  double database_frame_fill = 0.0;
  ViewSamplingParams query_views;        // every object's query images
  int width = 320, height = 240;         // pixels, Kinect v1 field of view at that size
  LightingParams database_lighting;      // the database renders' lighting (no camera effects)
  std::string condition;                 // the query condition of this experiment (query_condition)
  QueryCondition query;                  // conditions[condition]
  int top_k = 5;                         // the k of the top-k column besides top-1
  std::vector<MethodSpec> methods;       // image retrievers
};

/// Reads and validates the family's keys; every condition is read (a bad one fails even when another
/// is chosen) and every method is created once. Errors name file:line:col.
Status ReadRetrievalParams(const ExperimentSpec& spec, const Registries& registries, RetrievalParams* p);

/// Every column of the family's rows.
struct RetrievalRows {
  RetrievalRows();
  kit::RowSchema schema;
  kit::LabelField method_name, category, object, query_view, predicted, nearest_id;
  kit::ValueField top1, tied_at_top, top_k_hit, truth_rank, average_precision;
  kit::TimingField query, search;
  kit::KeyedField<kit::TimingField> stage;  // "stage.<name>": the method's own stage times
};

/// The family's row fields (built once).
const RetrievalRows& Rows();

/// The database, rendered once and learnt by every method on first use, concurrently by trial
/// workers: each method trains once (the first worker to need it; others needing the same method
/// wait), the database images are rendered once and released when every method has trained. The
/// methods share one extraction cache (methods/api/extraction_cache.h), so a database image's
/// features are computed once for all methods that use the same detector.
class TrainedRetrievers {
 public:
  TrainedRetrievers(const RetrievalParams& params, std::vector<std::unique_ptr<ImageRetriever>> methods,
                    uint64_t seed);
  /// Method `m` trained on the database, or the error its training (or the rendering) gave; the
  /// same error for every later caller. A stop request (WorkerContext::stop) is not kept: the next
  /// caller tries again.
  Result<const ImageRetriever*> Trained(size_t m, WorkerContext& context);
  size_t size() const { return methods_.size(); }
  /// The textured library (MakeLibrary), made on first use and kept for the queries.
  Result<std::shared_ptr<const std::vector<CadModel>>> Library();
  /// Counts `detector`'s keypoints on every database image when the database is rendered (call before
  /// the first Trained): how dense the stand-in database is, whatever the methods extract.
  void CountKeypointsWith(std::shared_ptr<const LocalFeatureDetector> detector) { counter_ = std::move(detector); }
  /// Mean keypoints per database image by category, in category order, then "all" over every image;
  /// empty until the database was rendered with a counter, or when the counter failed on an image.
  std::vector<std::pair<std::string, double>> DatabaseKeypoints();

 private:
  struct Slot {
    std::mutex mutex;
    bool done = false;
    Status status;
  };
  Result<std::shared_ptr<const std::vector<LabeledSample>>> Database(WorkerContext& context);

  const RetrievalParams& p_;
  uint64_t seed_;
  std::vector<std::unique_ptr<ImageRetriever>> methods_;
  std::vector<std::unique_ptr<Slot>> slots_;
  std::shared_ptr<ExtractionCache> cache_;
  std::mutex library_mutex_;
  std::shared_ptr<const std::vector<CadModel>> library_;
  Status library_status_;
  std::mutex database_mutex_;
  std::shared_ptr<const std::vector<LabeledSample>> database_;
  std::shared_ptr<const LocalFeatureDetector> counter_;
  std::vector<std::pair<std::string, double>> database_keypoints_;  // under database_mutex_
  size_t trained_ = 0;  // methods done (under database_mutex_)
};

/// The library of `p`: one CadModel per entry of p.objects, in that order.
Result<std::vector<CadModel>> MakeLibrary(const RetrievalParams& p);

/// The render options of the family's images: RGB only, under `lighting`.
RenderOptions ImageRenderOptions(const LightingParams& lighting);

/// `poses` (T_obj_cam, each looking at the object origin) moved along their viewing rays so that the
/// mesh's bounding sphere (centre: its box centre; radius: half the box diagonal) spans `fill` of the
/// image's shorter side, looking at the sphere's centre; `fill` <= 0 returns them unchanged.
std::vector<Pose> FramedPoses(const std::vector<Pose>& poses, const Mesh& mesh, const CameraIntrinsics& intrinsics,
                              double fill);

/// What the report is built from besides the rows.
struct RetrievalReportInput {
  const RetrievalParams* params;
  size_t objects;  // objects in the library
};

/// Every metric name AggregateRetrievalRows reports (PlannedExperiment::MetricNames).
std::vector<std::string> RetrievalMetricNames(const RetrievalReportInput& in);

/// Metrics (top-1, top-k, mAP, search and query time per method; feature time), the summary table and
/// the per-category table.
Status AggregateRetrievalRows(const std::vector<reports::ResultRow>& rows, const RetrievalReportInput& in,
                              reports::ExperimentReport* report);

}  // namespace perceptbench::experiments::retrieval
