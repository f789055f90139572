#include "experiments/families/image_retrieval/textured_retrieval.h"

#include <algorithm>
#include <chrono>
#include <optional>

#include "datasets/core/rng.h"
#include "experiments/evaluators/retrieval_metrics.h"
#include "experiments/families/image_retrieval/retrieval_family.h"
#include "experiments/families/kit/mesh_folder_dataset.h"
#include "experiments/families/kit/trial_rows.h"
#include "methods/register_builtin.h"

namespace perceptbench::experiments {
namespace {

using reports::ResultRow;
using retrieval::RetrievalParams;
using retrieval::Rows;
using Clock = std::chrono::steady_clock;

class ImageRetrievalPlan final : public PlannedExperiment {
 public:
  ImageRetrievalPlan(std::shared_ptr<const Registries> methods, const ExperimentSpec& spec,
                     std::unique_ptr<RetrievalParams> params)
      : spec_(spec), p_(std::move(params)), methods_(std::move(methods)) {
    query_poses_ = SampleViews(p_->query_views).value();
    std::vector<std::unique_ptr<ImageRetriever>> made;
    for (const auto& m : p_->methods) made.push_back(methods_->image_retrievers.Create(m.name, m.params).value());
    trained_ = std::make_unique<retrieval::TrainedRetrievers>(*p_, std::move(made), spec_.seed);
    for (size_t object = 0; object < p_->objects.size(); ++object) {
      for (size_t q = 0; q < query_poses_.size(); ++q) {
        trials_.push_back({p_->objects[object].category, p_->objects[object].id, object, q});
        ids_.push_back("object=" + trials_.back().object_id + "/view=" + std::to_string(q));
      }
    }
    objects_ = p_->objects.size();
  }

  const std::vector<std::string>& TrialIds() const override { return ids_; }

  std::vector<ResultRow> RunTrial(size_t index, WorkerContext& context) const override {
    const Trial& t = trials_[index];
    const retrieval::RetrievalRows& f = Rows();
    kit::TrialRows rows(ids_[index], {{f.category.key(), t.category},
                                      {f.object.key(), t.object_id},
                                      {f.query_view.key(), std::to_string(t.view)}});
    auto query = MakeQuery(t, ids_[index], context);
    if (!query.ok()) return rows.FailAll(MethodLabels(p_->methods), query.status());
    // Training order starts at this trial's method, so two workers that reach their first trial
    // together train two methods at once; the rows keep the methods' order.
    const size_t n = p_->methods.size();
    std::vector<std::optional<Result<const ImageRetriever*>>> trained(n);
    for (size_t k = 0; k < n; ++k) {
      const size_t m = (index + k) % n;
      trained[m].emplace(trained_->Trained(m, context));
    }
    for (size_t m = 0; m < n; ++m) rows.Add(RunMethod(m, *trained[m], *query, t, rows));
    return rows.Take();
  }

  Status Aggregate(const std::vector<ResultRow>& rows, reports::ExperimentReport* report) const override {
    PB_RETURN_IF_ERROR(retrieval::AggregateRetrievalRows(rows, {p_.get(), objects_}, report));
    if (p_->folder) kit::AddMeshFolderReport(*p_->folder, report);
    return Status::Ok();
  }

  const kit::RowSchema* RowFields() const override { return &Rows().schema; }
  std::optional<std::vector<std::string>> MetricNames() const override {
    return retrieval::RetrievalMetricNames({p_.get(), objects_});
  }

 private:
  struct Trial {
    std::string category, object_id;
    size_t object;  // index in the library (category-major)
    size_t view;    // index in the query views
  };

  /// The query image: rendered under the condition's lighting, then its camera effects. The noise
  /// stream depends on the object and view only (common random numbers across conditions).
  Result<Sample> MakeQuery(const Trial& t, const std::string& own_id, WorkerContext& context) const {
    PB_ASSIGN_OR_RETURN(std::shared_ptr<const std::vector<CadModel>> library, trained_->Library());
    const CadModel& model = library->at(t.object);
    const RenderOptions ro = retrieval::ImageRenderOptions(p_->query.lighting);
    PB_ASSIGN_OR_RETURN(RenderedView view,
                        context.RenderCached(model.id, *model.mesh, CameraIntrinsics::KinectV1(p_->width, p_->height),
                                             query_poses_[t.view], ro));
    const std::string data_id = model.id + "/query_view_" + std::to_string(t.view);
    Sample q;
    PB_ASSIGN_OR_RETURN(q.rgb, ApplyCameraEffects(view.rgb, p_->query.effects,
                                                  StreamSeed(spec_.seed, data_id, "camera_effects")));
    q.id = "query/" + p_->condition + "/" + data_id;
    q.seed = StreamSeed(spec_.seed, own_id, "method");
    return q;
  }

  ResultRow RunMethod(size_t m, const Result<const ImageRetriever*>& method, const Sample& query, const Trial& t,
                      const kit::TrialRows& rows) const {
    const retrieval::RetrievalRows& f = Rows();
    ResultRow row = rows.Start(p_->methods[m].label);
    f.method_name.Set(&row, p_->methods[m].name);
    if (!method.ok()) {
      kit::MarkFailed(&row, method.status(), "training");
      return row;
    }
    const auto t0 = Clock::now();
    const RetrievalResult r = (*method)->Query(query);
    f.query.Set(&row, std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    double search_ms = 0;
    for (const auto& stage : r.times.stages) {
      f.stage.At("stage." + stage.stage).Set(&row, stage.ms);
      if (stage.stage != "image" && stage.stage != "features") search_ms += stage.ms;
    }
    if (!r.status.ok()) {
      kit::MarkFailed(&row, r.status);
      return row;
    }
    f.search.Set(&row, search_ms);
    // Only the labels the query gave evidence for are ranked (image_retriever.h with_evidence): a query
    // that matched nothing predicts nothing, whatever the label order.
    evaluators::RankedQuery ranked;
    ranked.relevant = {t.object_id};
    for (size_t i = 0; i < r.with_evidence && i < r.ranking.size(); ++i) ranked.ranking.push_back(r.ranking[i].label);
    const auto top1 = evaluators::RetrievalTopK({ranked}, 1);
    const auto topk = evaluators::RetrievalTopK({ranked}, p_->top_k);
    const auto ap = evaluators::AveragePrecisionOfRanking(ranked);
    if (!top1.ok() || !topk.ok() || !ap.ok()) {
      kit::MarkFailed(&row, !top1.ok() ? top1.status() : !topk.ok() ? topk.status() : ap.status(), "ranking");
      return row;
    }
    // Labels tied at the best score share the top-1 credit (the expected top-1 of a random tie-break).
    const auto tied_end = ranked.ranking.begin() + static_cast<std::ptrdiff_t>(std::min(r.tied_at_top, ranked.ranking.size()));
    const bool truth_tied = std::find(ranked.ranking.begin(), tied_end, t.object_id) != tied_end;
    f.top1.Set(&row, truth_tied && r.tied_at_top > 1 ? 1.0 / static_cast<double>(r.tied_at_top) : *top1);
    f.tied_at_top.Set(&row, static_cast<double>(r.tied_at_top));
    f.top_k_hit.Set(&row, *topk);
    f.average_precision.Set(&row, *ap);
    f.predicted.Set(&row, r.TopLabel());
    f.nearest_id.Set(&row, r.with_evidence == 0 ? "" : r.ranking.front().nearest_id);
    // The truth's rank; a truth without evidence takes the mean rank of the unranked labels.
    const auto it = std::find(ranked.ranking.begin(), ranked.ranking.end(), t.object_id);
    const double unranked = static_cast<double>(r.ranking.size() - ranked.ranking.size());
    f.truth_rank.Set(&row, it != ranked.ranking.end() ? double(it - ranked.ranking.begin() + 1)
                                                      : double(ranked.ranking.size()) + (unranked + 1.0) / 2.0);
    return row;
  }

  ExperimentSpec spec_;
  std::unique_ptr<RetrievalParams> p_;
  std::shared_ptr<const Registries> methods_;
  std::vector<Pose> query_poses_;
  std::unique_ptr<retrieval::TrainedRetrievers> trained_;  // mutable state behind its own locks
  std::vector<Trial> trials_;
  std::vector<std::string> ids_;
  size_t objects_ = 0;
};

}  // namespace

Result<std::unique_ptr<PlannedExperiment>> PlanImageRetrieval(const ExperimentSpec& spec, const FamilyContext& context) {
  auto params = std::make_unique<retrieval::RetrievalParams>();
  PB_RETURN_IF_ERROR(retrieval::ReadRetrievalParams(spec, *context.methods, params.get()));
  return std::unique_ptr<PlannedExperiment>(new ImageRetrievalPlan(context.methods, spec, std::move(params)));
}

}  // namespace perceptbench::experiments
