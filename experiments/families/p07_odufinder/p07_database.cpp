// The trials of the "p07_database" family (p07_database.h): one (database, method) pair: render and
// describe the database, train the method's tree, add the held-back objects where asked, query.
#include "experiments/families/p07_odufinder/p07_database.h"

#include <algorithm>
#include <chrono>
#include <nlohmann/json.hpp>

#include "datasets/core/rng.h"
#include "experiments/families/image_retrieval/retrieval_family.h"
#include "experiments/families/kit/trial_rows.h"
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
        trials_.push_back({d, m});
        ids_.push_back("database=" + p_->databases[d].name + "/method=" + p_->databases[d].methods[m].spec.label);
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
    if (Status s = RunMethod(db, method, context, &row); !s.ok()) kit::MarkFailed(&row, s);
    rows.Add(std::move(row));
    return rows.Take();
  }

  Status Aggregate(const std::vector<ResultRow>& rows, reports::ExperimentReport* report) const override {
    return p07::AggregateDatabaseRows(rows, *p_, report);
  }
  const kit::RowSchema* RowFields() const override { return &DbRows().schema; }
  std::optional<std::vector<std::string>> MetricNames() const override { return p07::DatabaseMetricNames(*p_); }

 private:
  struct Trial {
    size_t database, method;
  };

  Status RunMethod(const p07::DatabaseSpec& db, const p07::DatabaseMethod& method, WorkerContext& context,
                   ResultRow* row) const;
  Status Query(const p07::OduFinder& odu, const p07::BuiltDatabase& built, ResultRow* row) const;

  ExperimentSpec spec_;
  std::unique_ptr<p07::DatabaseParams> p_;
  std::shared_ptr<const Registries> methods_;
  std::vector<Trial> trials_;
  std::vector<std::string> ids_;
};

Status DatabasePlan::RunMethod(const p07::DatabaseSpec& db, const p07::DatabaseMethod& method, WorkerContext& context,
                               ResultRow* row) const {
  const p07::DatabaseRows& f = DbRows();
  PB_ASSIGN_OR_RETURN(std::unique_ptr<ImageRetriever> made,
                      methods_->image_retrievers.Create(method.spec.name, method.spec.params));
  auto* odu = dynamic_cast<p07::OduFinder*>(made.get());
  if (odu == nullptr) return InvalidInput("p07_database: method '" + method.spec.label + "' is not a p07_odufinder");
  const std::unique_ptr<LocalFeatureDetector> detector = MakeOpenCvDetector(odu->params().detector);
  PB_ASSIGN_OR_RETURN(const p07::BuiltDatabase built,
                      p07::BuildDatabase(db, &p_->queries, p_->width, p_->height, *detector, context.stop(), spec_.seed));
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
    const p07::OduQueryDetail d = odu.QueryDetailed(q.sample);
    if (!d.result.status.ok()) return d.result.status;
    const StageTimes& t = d.result.times;
    sift += t.Get("features");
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

}  // namespace

RenderOptions OnBackground(double grey) {
  RenderOptions ro = retrieval::ImageRenderOptions(LightingParams{});
  ro.background_rgb = Eigen::Vector3f::Constant(static_cast<float>(grey));
  return ro;
}

Result<BuiltDatabase> BuildDatabase(const DatabaseSpec& db, const QuerySpec* queries, int width, int height,
                                    const LocalFeatureDetector& detector, const StopToken& stop, uint64_t seed) {
  const CameraIntrinsics K = CameraIntrinsics::KinectV1(width, height);
  PB_ASSIGN_OR_RETURN(const std::vector<Pose> db_poses, SampleViews(db.views));
  std::vector<Pose> query_poses;
  if (queries != nullptr) {
    PB_ASSIGN_OR_RETURN(query_poses, SampleViews(queries->views));
  }
  const RenderOptions db_options = OnBackground(db.background_grey);
  const RenderOptions query_options = OnBackground(queries != nullptr ? queries->background_grey : 0.0);
  BuiltDatabase built;
  built.objects = static_cast<int>(db.products.categories.size()) * db.products.instances_per_category;
  const std::vector<bool> added =
      db.added_objects > 0 ? EvenlySpread(built.objects, db.added_objects) : std::vector<bool>(built.objects, false);
  std::vector<bool> queried = EvenlySpread(built.objects, db.query_objects);
  std::unique_ptr<Renderer> renderer;
  int uploaded = 0, object = 0;
  for (const std::string& category : db.products.categories) {
    for (int variant = 0; variant < db.products.instances_per_category; ++variant, ++object) {
      PB_RETURN_IF_ERROR(stop.Check("building the p07 database"));
      const auto t_render = Clock::now();
      if (!renderer || uploaded == kProductsPerRenderer) {
        renderer.reset();
        PB_ASSIGN_OR_RETURN(renderer, CreateOffscreenRenderer());
        uploaded = 0;
      }
      PB_ASSIGN_OR_RETURN(const CadModel model, textures::MakeProduct(db.products, category, variant));
      PB_ASSIGN_OR_RETURN(const MeshHandle mesh, renderer->Upload(*model.mesh));
      ++uploaded;
      const std::vector<RenderItem> items = {RenderItem{mesh, Pose::Identity(), 1}};
      const std::vector<Pose> poses = retrieval::FramedPoses(db_poses, *model.mesh, K, db.frame_fill);
      std::vector<RgbImage> images;
      for (const Pose& pose : poses) {
        PB_ASSIGN_OR_RETURN(RenderedView view, renderer->Render(K, pose, items, db_options));
        images.push_back(std::move(view.rgb));
      }
      built.added_objects += added[object];
      if (queries != nullptr && (queried[object] || added[object])) {
        const std::vector<Pose> q = retrieval::FramedPoses(query_poses, *model.mesh, K, queries->frame_fill);
        for (size_t v = 0; v < q.size(); ++v) {
          PB_ASSIGN_OR_RETURN(RenderedView view, renderer->Render(K, q[v], items, query_options));
          QueryImage query{{}, model.id, added[object]};
          query.sample.id = "query/" + db.name + "/" + model.id + "/view_" + std::to_string(v);
          query.sample.rgb = std::move(view.rgb);
          query.sample.seed = StreamSeed(seed, query.sample.id, "method");
          built.queries.push_back(std::move(query));
        }
      }
      built.render_ms += MsSince(t_render);
      for (size_t v = 0; v < images.size(); ++v) {
        Sample s;
        s.id = "database/" + db.name + "/" + model.id + "/view_" + std::to_string(v);
        s.rgb = std::move(images[v]);
        const auto t_sift = Clock::now();
        const LocalFeatureResult r = detector.Detect(s);
        built.sift_ms += MsSince(t_sift);
        if (!r.status.ok()) return r.status.WithContext(s.id);
        built.features += double(r.features->size());
        built.documents.push_back({model.id, s.id, r.features});
        built.document_added.push_back(added[object]);
      }
    }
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
