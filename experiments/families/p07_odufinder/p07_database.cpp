// The trials of the "p07_database" family (p07_database.h): one (database, method) pair: render and
// describe the database, train the method's tree, add the held-back objects where asked, query.
#include "experiments/families/p07_odufinder/p07_database.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <functional>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "datasets/core/rng.h"
#include "experiments/families/image_retrieval/retrieval_family.h"
#include "experiments/families/kit/trial_rows.h"
#include "experiments/families/p07_odufinder/p07_photo_database.h"
#include "experiments/runner/thread_budget.h"
#include "experiments/runner/worker_context.h"
#include "methods/p07_odufinder/odufinder.h"
#include "methods/register_builtin.h"
#include "renderers/renderer.h"

namespace perceptbench::experiments {
namespace {

using p07::DbRows;
using reports::ResultRow;
using Clock = std::chrono::steady_clock;

double MsSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

class DatabasePlan final : public PlannedExperiment {
 public:
  DatabasePlan(std::shared_ptr<const Registries> methods, const ExperimentSpec& spec,
               std::unique_ptr<p07::DatabaseParams> p)
      : spec_(spec), p_(std::move(p)), methods_(std::move(methods)) {
    for (size_t d = 0; d < p_->databases.size(); ++d) {
      for (size_t m = 0; m < p_->databases[d].methods.size(); ++m) {
        // One build per (database, detector): methods that share both share the images' features.
        const p07::DatabaseMethod& method = p_->databases[d].methods[m];
        const std::string key = p_->databases[d].name + "\n" + method.spec.params.value("detector", nlohmann::json()).dump();
        std::unique_ptr<SharedBuild>& build = builds_[key];
        if (!build) build = std::make_unique<SharedBuild>();
        ++build->users;
        trials_.push_back({d, m, build.get()});
        ids_.push_back("database=" + p_->databases[d].name + "/method=" + method.spec.label);
      }
    }
  }

  const std::vector<std::string>& TrialIds() const override { return ids_; }

  std::vector<ResultRow> RunTrial(size_t index, WorkerContext& context) const override {
    const Trial& t = trials_[index];
    const p07::DatabaseSpec& db = p_->databases[t.database];
    const p07::DatabaseMethod& method = db.methods[t.method];
    const p07::DatabaseRows& f = DbRows();
    kit::TrialRows rows(ids_[index], {{f.database.key(), db.name}});
    ResultRow row = rows.Start(method.spec.label);
    f.method_name.Set(&row, method.spec.name);
    f.adding.Set(&row, method.adding == p07::Adding::kAllAtOnce ? "all_at_once" : "add_without_rebuild");
    if (Status s = RunMethod(t, context, &row); !s.ok()) kit::MarkFailed(&row, s);
    Done(t.build);
    rows.Add(std::move(row));
    return rows.Take();
  }

  Status Aggregate(const std::vector<ResultRow>& rows, reports::ExperimentReport* report) const override {
    return p07::AggregateDatabaseRows(rows, *p_, report);
  }
  const kit::RowSchema* RowFields() const override { return &DbRows().schema; }
  std::optional<std::vector<std::string>> MetricNames() const override { return p07::DatabaseMetricNames(*p_); }

 private:
  /// A database built once for the trials that use it (the others wait), released after the last.
  struct SharedBuild {
    RunOnce once;
    std::mutex mutex;  // guards built and users
    std::shared_ptr<const p07::BuiltDatabase> built;
    int users = 0;  // trials that have not finished with it
  };
  struct Trial {
    size_t database, method;
    SharedBuild* build;
  };

  /// The trial's database, built by the first trial that asks (`detector` on its images).
  Result<std::shared_ptr<const p07::BuiltDatabase>> Built(const Trial& t, const LocalFeatureDetector& detector,
                                                          WorkerContext& context) const;
  /// The trial is done with its database; the last one frees it.
  static void Done(SharedBuild* build) {
    std::lock_guard<std::mutex> lock(build->mutex);
    if (--build->users == 0) build->built.reset();
  }

  Status RunMethod(const Trial& t, WorkerContext& context, ResultRow* row) const;
  Status Query(const p07::OduFinder& odu, const p07::BuiltDatabase& built, ResultRow* row) const;

  ExperimentSpec spec_;
  std::unique_ptr<p07::DatabaseParams> p_;
  std::shared_ptr<const Registries> methods_;
  std::vector<Trial> trials_;
  std::vector<std::string> ids_;
  std::map<std::string, std::unique_ptr<SharedBuild>> builds_;  // by database name + detector params
};

Result<std::shared_ptr<const p07::BuiltDatabase>> DatabasePlan::Built(const Trial& t, const LocalFeatureDetector& detector,
                                                                      WorkerContext& context) const {
  const p07::DatabaseSpec& db = p_->databases[t.database];
  SharedBuild& b = *t.build;
  PB_RETURN_IF_ERROR(b.once.Run(
      [&]() -> Status {
        PB_ASSIGN_OR_RETURN(p07::BuiltDatabase built, p07::BuildDatabase(db, &p_->queries, p_->width, p_->height,
                                                                          detector, context.stop(), spec_.seed));
        std::lock_guard<std::mutex> lock(b.mutex);
        b.built = std::make_shared<const p07::BuiltDatabase>(std::move(built));
        return Status::Ok();
      },
      context.stop()));
  std::lock_guard<std::mutex> lock(b.mutex);
  if (b.built == nullptr) return InternalError("p07_database: database '" + db.name + "' used after its last trial");
  return b.built;
}

Status DatabasePlan::RunMethod(const Trial& t, WorkerContext& context, ResultRow* row) const {
  const p07::DatabaseSpec& db = p_->databases[t.database];
  const p07::DatabaseMethod& method = db.methods[t.method];
  const p07::DatabaseRows& f = DbRows();
  PB_ASSIGN_OR_RETURN(std::unique_ptr<ImageRetriever> made,
                      methods_->image_retrievers.Create(method.spec.name, method.spec.params));
  auto* odu = dynamic_cast<p07::OduFinder*>(made.get());
  if (odu == nullptr) return InvalidInput("p07_database: method '" + method.spec.label + "' is not a p07_odufinder");
  const std::unique_ptr<LocalFeatureDetector> detector = MakeOpenCvDetector(odu->params().detector);
  PB_ASSIGN_OR_RETURN(const std::shared_ptr<const p07::BuiltDatabase> shared, Built(t, *detector, context));
  const p07::BuiltDatabase& built = *shared;
  const bool later = method.adding == p07::Adding::kAddWithoutRebuild;
  std::vector<p07::OduFinder::Document> first, more;
  for (size_t i = 0; i < built.documents.size(); ++i) {
    (later && built.document_added[i] ? more : first).push_back(built.documents[i]);
  }
  PB_RETURN_IF_ERROR(context.stop().Check("training the p07 database"));
  p07::OduFinder::TrainTimes times;
  // One tree seed per database: every method of a database starts its k-means from the same draws.
  PB_RETURN_IF_ERROR(odu->TrainOnFeatures(first, StreamSeed(spec_.seed, "database=" + db.name, "tree"), &times));
  if (later) {
    const auto t0 = Clock::now();
    PB_RETURN_IF_ERROR(odu->AddDocumentFeatures(more));
    f.add.Set(row, MsSince(t0));
  }
  f.objects.Set(row, built.objects);
  if (db.photos != nullptr) {
    f.skipped_images.Set(row, double(built.skipped.size()));
    std::string left_out;
    for (const std::string& s : built.skipped) left_out += (left_out.empty() ? "" : "; ") + s;
    if (!left_out.empty()) row->message = "left out " + std::to_string(built.skipped.size()) + " image(s): " + left_out;
  }
  f.images.Set(row, double(built.documents.size()));
  f.features.Set(row, built.features);
  f.leaves.Set(row, odu->tree()->num_leaves());
  f.added_objects.Set(row, later ? built.added_objects : 0);
  f.added_images.Set(row, double(more.size()));
  f.render.Set(row, built.render_ms);
  f.sift.Set(row, built.sift_ms);
  f.tree.Set(row, times.tree_ms);
  f.index.Set(row, times.index_ms);
  return Query(*odu, built, row);
}

Status DatabasePlan::Query(const p07::OduFinder& odu, const p07::BuiltDatabase& built, ResultRow* row) const {
  const p07::DatabaseRows& f = DbRows();
  double sift = 0, clustering = 0, quantise = 0, find = 0, keypoints = 0, clusters = 0;
  int top1 = 0, top5 = 0, added = 0, top1_added = 0;
  for (const p07::QueryImage& q : built.queries) {
    p07::OduQueryDetail d;
    odu.QueryFeatures(*q.features, q.id, &d);
    if (!d.result.status.ok()) return d.result.status;
    const StageTimes& t = d.result.times;
    sift += q.sift_ms;
    clustering += t.Get("clustering");
    quantise += t.Get("quantise");
    find += t.Get("find");
    keypoints += d.keypoints;
    clusters += d.clusters_queried;
    // Retrieval rank with the unknown flag aside (Table I's databases have no unknown objects); only
    // labels with evidence are ranked.
    const size_t ranked = std::min<size_t>({d.result.with_evidence, d.result.ranking.size(), 5});
    int rank = 0;
    for (size_t k = 0; k < ranked && rank == 0; ++k) rank = d.result.ranking[k].label == q.label ? int(k) + 1 : 0;
    top1 += rank == 1;
    top5 += rank >= 1;
    added += q.added;
    top1_added += q.added && rank == 1;
  }
  const double n = double(built.queries.size());
  f.queries.Set(row, n);
  if (n == 0) return Status::Ok();
  f.query_sift.Set(row, sift / n);
  f.query_clustering.Set(row, clustering / n);
  f.query_quantise.Set(row, quantise / n);
  f.query_find.Set(row, find / n);
  f.query_keypoints.Set(row, keypoints / n);
  f.clusters_queried.Set(row, clusters / n);
  f.top1.Set(row, top1 / n);
  f.top5.Set(row, top5 / n);
  f.queries_added.Set(row, added);
  f.queries_old.Set(row, n - added);
  if (added > 0) f.top1_added.Set(row, double(top1_added) / added);
  if (n - added > 0) f.top1_old.Set(row, double(top1 - top1_added) / (n - added));
  return Status::Ok();
}

}  // namespace

namespace p07 {
namespace {

// A renderer keeps every uploaded mesh (and its texture atlas, megabytes each) until it is destroyed:
// a fresh one every this many products bounds the memory of a 3500-product catalogue.
constexpr int kProductsPerRenderer = 32;

/// One product's share of a BuiltDatabase.
struct ProductPart {
  std::vector<OduFinder::Document> documents;
  std::vector<QueryImage> queries;
  double features = 0, render_ms = 0, sift_ms = 0;
};

/// What every product of one BuildDatabase call shares: the views, the options and the detector.
struct BuildInputs {
  const DatabaseSpec& db;
  const QuerySpec* queries;
  CameraIntrinsics K;
  std::vector<Pose> db_poses, query_poses;
  RenderOptions db_options, query_options;
  const LocalFeatureDetector& detector;
  uint64_t seed;
};

/// The features of `sample` by `detector`, timed (ms added to *ms); an error names the sample.
Result<std::shared_ptr<const LocalFeatures>> Describe(const LocalFeatureDetector& detector, const Sample& sample,
                                                      double* ms) {
  const auto t0 = Clock::now();
  LocalFeatureResult r = detector.Detect(sample);
  *ms += MsSince(t0);
  if (!r.status.ok()) return r.status.WithContext(sample.id);
  return std::move(r.features);
}

/// Renders `views` of one uploaded product, framed at `fill`, as samples "<prefix>/view_<i>".
Result<std::vector<Sample>> RenderSamples(const BuildInputs& in, const CadModel& model, const MeshHandle& mesh,
                                          const std::vector<Pose>& views, double fill, const RenderOptions& options,
                                          const std::string& prefix, Renderer& renderer) {
  const std::vector<RenderItem> items = {RenderItem{mesh, Pose::Identity(), 1}};
  std::vector<Sample> samples;
  for (const Pose& pose : retrieval::FramedPoses(views, *model.mesh, in.K, fill)) {
    PB_ASSIGN_OR_RETURN(RenderedView view, renderer.Render(in.K, pose, items, options));
    Sample s;
    s.id = prefix + "/view_" + std::to_string(samples.size());
    s.rgb = std::move(view.rgb);
    s.seed = StreamSeed(in.seed, s.id, "method");
    samples.push_back(std::move(s));
  }
  return samples;
}

/// Makes, renders and describes product `variant` of `category` on `renderer`: its database images
/// and, when it is `queried`, its query renders (their features; the images are not kept).
Result<ProductPart> BuildProduct(const BuildInputs& in, const std::string& category, int variant, bool added,
                                 bool queried, Renderer& renderer) {
  ProductPart part;
  const auto t_render = Clock::now();
  PB_ASSIGN_OR_RETURN(const CadModel model, textures::MakeProduct(in.db.products, category, variant));
  PB_ASSIGN_OR_RETURN(const MeshHandle mesh, renderer.Upload(*model.mesh));
  PB_ASSIGN_OR_RETURN(const std::vector<Sample> images,
                      RenderSamples(in, model, mesh, in.db_poses, in.db.frame_fill, in.db_options,
                                    "database/" + in.db.name + "/" + model.id, renderer));
  std::vector<Sample> query_images;
  if (in.queries != nullptr && queried) {
    PB_ASSIGN_OR_RETURN(query_images, RenderSamples(in, model, mesh, in.query_poses, in.queries->frame_fill,
                                                    in.query_options, "query/" + in.db.name + "/" + model.id, renderer));
  }
  part.render_ms = MsSince(t_render);
  for (const Sample& s : images) {
    PB_ASSIGN_OR_RETURN(std::shared_ptr<const LocalFeatures> f, Describe(in.detector, s, &part.sift_ms));
    part.features += double(f->size());
    part.documents.push_back({model.id, s.id, std::move(f)});
  }
  for (const Sample& s : query_images) {
    QueryImage q;
    q.id = s.id;
    q.label = model.id;
    q.added = added;
    PB_ASSIGN_OR_RETURN(q.features, Describe(in.detector, s, &q.sift_ms));
    part.queries.push_back(std::move(q));
  }
  return part;
}

/// Runs work(k) for k = 0 .. n - 1 on the calling thread and on helper threads from the run's budget
/// (--threads is the ceiling, runner/thread_budget.h), each thread with its own `State` (e.g. a
/// renderer: a GL context is bound to its thread). The budget is asked again before each item: a
/// worker that starts waiting for this work (RunOnce) lends its thread, and a helper joins. Stops
/// taking items once work returns false.
template <class State>
void ForEachOnThreads(int n, const std::function<bool(int, State&)>& work) {
  std::atomic<int> next{0};
  std::atomic<bool> go{true};
  auto loop = [&](bool recruiting, const std::function<void()>& recruit) {
    State state;
    for (int k = next++; k < n && go; k = next++) {
      if (recruiting) recruit();
      if (!work(k, state)) go = false;
    }
  };
  const int max_helpers = std::min(n, static_cast<int>(std::max(1u, std::thread::hardware_concurrency()))) - 1;
  std::vector<std::thread> helpers;
  const std::function<void()> recruit = [&]() {
    while (static_cast<int>(helpers.size()) < max_helpers && next < n && go && ThreadBudget::AcquireExtra(1) == 1) {
      helpers.emplace_back(loop, false, recruit);
    }
  };
  loop(true, recruit);
  for (std::thread& t : helpers) t.join();
  ThreadBudget::Release(static_cast<int>(helpers.size()));
}

/// A thread's renderer, replaced every kProductsPerRenderer products.
struct RendererSlot {
  std::unique_ptr<Renderer> renderer;
  int uploaded = 0;

  Result<Renderer*> Next() {
    if (!renderer || uploaded == kProductsPerRenderer) {
      renderer.reset();
      PB_ASSIGN_OR_RETURN(renderer, CreateOffscreenRenderer());
      uploaded = 0;
    }
    ++uploaded;
    return renderer.get();
  }
};

}  // namespace

RenderOptions OnBackground(double grey) {
  RenderOptions ro = retrieval::ImageRenderOptions(LightingParams{});
  ro.background_rgb = Eigen::Vector3f::Constant(static_cast<float>(grey));
  return ro;
}

Result<BuiltDatabase> BuildDatabase(const DatabaseSpec& db, const QuerySpec* queries, int width, int height,
                                    const LocalFeatureDetector& detector, const StopToken& stop, uint64_t seed) {
  if (db.photos != nullptr) return BuildPhotoDatabase(db, detector, stop, seed);
  BuildInputs in{db,
                 queries,
                 CameraIntrinsics::KinectV1(width, height),
                 {},
                 {},
                 OnBackground(db.background_grey),
                 OnBackground(queries != nullptr ? queries->background_grey : 0.0),
                 detector,
                 seed};
  PB_ASSIGN_OR_RETURN(in.db_poses, SampleViews(db.views));
  if (queries != nullptr) {
    PB_ASSIGN_OR_RETURN(in.query_poses, SampleViews(queries->views));
  }
  BuiltDatabase built;
  built.objects = static_cast<int>(db.products.categories.size()) * db.products.instances_per_category;
  const std::vector<bool> added =
      db.added_objects > 0 ? EvenlySpread(built.objects, db.added_objects) : std::vector<bool>(built.objects, false);
  const std::vector<bool> queried = EvenlySpread(built.objects, db.query_objects);
  // Products are independent; the parts are assembled in library order, so the database does not
  // depend on the thread count.
  std::vector<ProductPart> parts(static_cast<size_t>(built.objects));
  std::vector<Status> failures(static_cast<size_t>(built.objects));
  ForEachOnThreads<RendererSlot>(built.objects, [&](int k, RendererSlot& slot) {
    const size_t i = static_cast<size_t>(k);
    Result<ProductPart> part = [&]() -> Result<ProductPart> {
      PB_RETURN_IF_ERROR(stop.Check("building the p07 database"));
      PB_ASSIGN_OR_RETURN(Renderer* const renderer, slot.Next());
      const int per = db.products.instances_per_category;
      return BuildProduct(in, db.products.categories[i / static_cast<size_t>(per)], k % per, added[i],
                          queried[i] || added[i], *renderer);
    }();
    if (!part.ok()) {
      failures[i] = part.status();
      return false;
    }
    parts[i] = std::move(part).value();
    return true;
  });
  for (size_t i = 0; i < parts.size(); ++i) {
    if (!failures[i].ok()) return failures[i];
    ProductPart& part = parts[i];
    built.added_objects += added[i];
    built.features += part.features;
    built.render_ms += part.render_ms;
    built.sift_ms += part.sift_ms;
    for (OduFinder::Document& d : part.documents) {
      built.documents.push_back(std::move(d));
      built.document_added.push_back(added[i]);
    }
    for (QueryImage& q : part.queries) built.queries.push_back(std::move(q));
  }
  return built;
}

}  // namespace p07

Result<std::unique_ptr<PlannedExperiment>> PlanP07Database(const ExperimentSpec& spec, const FamilyContext& context) {
  auto params = std::make_unique<p07::DatabaseParams>();
  PB_RETURN_IF_ERROR(p07::ReadDatabaseParams(spec, *context.methods, params.get()));
  return std::unique_ptr<PlannedExperiment>(new DatabasePlan(context.methods, spec, std::move(params)));
}

}  // namespace perceptbench::experiments
