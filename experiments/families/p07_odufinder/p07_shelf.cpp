// The trials of the "p07_shelf" family (p07_shelf.h): one target product on a shelf, rendered under
// every condition from one seeded camera, queried by every method trained once on the catalogue.
#include "experiments/families/p07_odufinder/p07_shelf.h"

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <random>

#include "datasets/core/params_codec.h"
#include "datasets/core/rng.h"
#include "datasets/procedural/cad_library.h"
#include "datasets/procedural/primitives.h"
#include "experiments/families/kit/trial_rows.h"
#include "experiments/families/p07_odufinder/p07_cluster_purity.h"
#include "experiments/runner/worker_context.h"
#include "methods/api/extraction_cache.h"
#include "methods/baselines/opencv_images/opencv_features.h"
#include "methods/register_builtin.h"
#include "renderers/renderer.h"

namespace perceptbench::experiments {
namespace {

using p07::ShRows;
using reports::ResultRow;
using ShelfClock = std::chrono::steady_clock;

constexpr uint16_t kTargetId = 1;     // mask id of the target; neighbours 2, 3, ...
constexpr uint16_t kBoardId = 100;    // the occluding board
constexpr double kBoardGapM = 0.03;   // the board stands this far in front of the target's front, metres

/// Half the extent of an axis-aligned box (half sizes `half`) along a unit direction `d` of the xy plane.
double HalfExtent(const Eigen::Vector3d& half, const Eigen::Vector3d& d) {
  return std::abs(d.x()) * half.x() + std::abs(d.y()) * half.y() + std::abs(d.z()) * half.z();
}

/// A keypoint (u, v) of a photo downscaled by `scale` (a condition's resolution_scale, <= 1) in the
/// rendered view's pixels, where the masks are.
Eigen::Vector2d InRenderedPixels(double u, double v, double scale) { return {u / scale, v / scale}; }

/// The catalogue's trained methods, built on the first trial that needs them; their query features
/// come from one cache (the methods share the detector, so each render is described once).
struct TrainedCatalogue {
  RunOnce once;
  std::vector<std::unique_ptr<p07::OduFinder>> methods;
  std::shared_ptr<ExtractionCache> cache = std::make_shared<ExtractionCache>(ExtractionCache::Options{size_t{1} << 30});
};

/// One render of a trial: what the methods query, and what is true about it.
struct ShelfView {
  Sample sample;
  std::vector<std::string> in_view;  // target first, then the neighbours with a visible pixel
  double visible = 0;                // the target's visible share
  int target_keypoints = 0;
  MaskImage mask;                     // kTargetId + k: model k of the trial; kBoardId; 0 background
};


/// A trial's renders (one per condition) and its draws.
struct ShelfTrial {
  std::vector<ShelfView> views;
  double distance_m = 0, yaw_deg = 0;
  std::string neighbours;  // the neighbour ids placed, ';'-separated, in placing order
};

class ShelfPlan final : public PlannedExperiment {
 public:
  ShelfPlan(std::shared_ptr<const Registries> methods, const ExperimentSpec& spec, std::unique_ptr<p07::ShelfParams> p)
      : spec_(spec), p_(std::move(p)), methods_(std::move(methods)), trained_(std::make_unique<TrainedCatalogue>()) {
    const int objects = static_cast<int>(p_->catalogue.products.categories.size()) * p_->catalogue.products.instances_per_category;
    const std::vector<bool> picked = p07::EvenlySpread(objects, p_->targets);
    for (int i = 0; i < objects; ++i) {
      family_of_[ObjectId(i)] = textures::ProductFamily(p_->catalogue.products, ObjectCategory(i), ObjectVariant(i));
      if (!picked[static_cast<size_t>(i)]) continue;
      targets_.push_back(i);
      ids_.push_back("target=" + ObjectId(i));
    }
  }

  const std::vector<std::string>& TrialIds() const override { return ids_; }
  std::vector<ResultRow> RunTrial(size_t index, WorkerContext& context) const override;
  Status Aggregate(const std::vector<ResultRow>& rows, reports::ExperimentReport* report) const override {
    return p07::AggregateShelfRows(rows, *p_, report);
  }
  const kit::RowSchema* RowFields() const override { return &ShRows().schema; }
  std::optional<std::vector<std::string>> MetricNames() const override { return p07::ShelfMetricNames(*p_); }

 private:
  std::string ObjectCategory(int i) const {
    return p_->catalogue.products.categories[static_cast<size_t>(i / p_->catalogue.products.instances_per_category)];
  }
  int ObjectVariant(int i) const { return i % p_->catalogue.products.instances_per_category; }
  std::string ObjectId(int i) const { return procedural::CadModelId(ObjectCategory(i), ObjectVariant(i)); }

  Status TrainCatalogue(WorkerContext& context) const;
  Result<ShelfTrial> RenderViews(int target, const std::string& trial_id) const;
  std::vector<std::string> Labels() const {
    std::vector<std::string> labels;
    for (const p07::DatabaseMethod& m : p_->catalogue.methods) labels.push_back(m.spec.label);
    return labels;
  }

  ExperimentSpec spec_;
  std::unique_ptr<p07::ShelfParams> p_;
  std::shared_ptr<const Registries> methods_;
  std::unique_ptr<TrainedCatalogue> trained_;
  std::vector<int> targets_;
  std::vector<std::string> ids_;
  std::map<std::string, std::string> family_of_;  // product id -> its family (textures::ProductFamily)
};

Status ShelfPlan::TrainCatalogue(WorkerContext& context) const {
  return trained_->once.Run(
      [&]() -> Status {
        const p07::DatabaseSpec& db = p_->catalogue;
        std::vector<std::unique_ptr<p07::OduFinder>> made;
        for (const p07::DatabaseMethod& m : db.methods) {
          PB_ASSIGN_OR_RETURN(std::unique_ptr<ImageRetriever> r, methods_->image_retrievers.Create(m.spec.name, m.spec.params));
          if (dynamic_cast<p07::OduFinder*>(r.get()) == nullptr) {
            return InvalidInput("p07_shelf: '" + m.spec.label + "' is not a p07_odufinder");
          }
          made.emplace_back(static_cast<p07::OduFinder*>(r.release()));
        }
        // One catalogue build (render + describe) per distinct detector: a method's database holds the
        // features its queries are described with.
        std::map<std::string, p07::BuiltDatabase> built_by_detector;  // by the detector params' JSON
        // Methods with the same tree and detector params share the first one's tree (they differ in
        // how they query).
        for (size_t i = 0; i < made.size(); ++i) {
          PB_RETURN_IF_ERROR(context.stop().Check("training on the p07 catalogue"));
          size_t same = 0;
          while (same < i && !made[i]->ShareTreeOf(*made[same]).ok()) ++same;
          if (same < i) {
            HandExtractionCache(made[i].get(), trained_->cache);
            continue;
          }
          const std::string key = params::ToJson(made[i]->params().detector).dump();
          auto built = built_by_detector.find(key);
          if (built == built_by_detector.end()) {
            const auto detector = MakeOpenCvDetector(made[i]->params().detector);
            PB_ASSIGN_OR_RETURN(p07::BuiltDatabase b, p07::BuildDatabase(db, nullptr, p_->width, p_->height, *detector,
                                                                         context.stop(), spec_.seed));
            built = built_by_detector.emplace(key, std::move(b)).first;
          }
          PB_RETURN_IF_ERROR(made[i]->TrainOnFeatures(built->second.documents, StreamSeed(spec_.seed, "catalogue", "tree")));
          HandExtractionCache(made[i].get(), trained_->cache);
        }
        trained_->methods = std::move(made);
        return Status::Ok();
      },
      context.stop());
}

Result<ShelfTrial> ShelfPlan::RenderViews(int target, const std::string& trial_id) const {
  const p07::DatabaseSpec& db = p_->catalogue;
  const CameraIntrinsics K = CameraIntrinsics::KinectV1(p_->width, p_->height);
  Rng rng(StreamSeed(spec_.seed, trial_id, "shelf"));
  int max_neighbours = 0;
  for (const p07::ShelfCondition& c : p_->conditions) max_neighbours = std::max(max_neighbours, c.neighbours);
  const int objects = static_cast<int>(db.products.categories.size()) * db.products.instances_per_category;
  std::vector<int> others;
  for (int i = 0; i < objects; ++i) {
    if (i != target) others.push_back(i);
  }
  std::vector<int> neighbours = RandomSubset(others, static_cast<size_t>(max_neighbours), rng);
  std::shuffle(neighbours.begin(), neighbours.end(), rng);
  // The catalogue camera's direction from the product (its front) and the shelf's lateral axis.
  PB_ASSIGN_OR_RETURN(const std::vector<Pose> catalogue_poses, SampleViews(db.views));
  const Eigen::Vector3d t0 = catalogue_poses.front().translation();
  const double base_yaw = std::atan2(t0.y(), t0.x());
  const Eigen::Vector3d front(std::cos(base_yaw), std::sin(base_yaw), 0.0), lateral(-front.y(), front.x(), 0.0);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  ShelfTrial trial;
  trial.distance_m = p_->distance_min_m + (p_->distance_max_m - p_->distance_min_m) * u01(rng);
  trial.yaw_deg = p_->yaw_max_deg * (2.0 * u01(rng) - 1.0);
  const double elevation = p_->elevation_max_deg * u01(rng) * M_PI / 180.0;
  const double cam_yaw = base_yaw + trial.yaw_deg * M_PI / 180.0;
  const Eigen::Vector3d eye = trial.distance_m * Eigen::Vector3d(std::cos(elevation) * std::cos(cam_yaw),
                                                          std::cos(elevation) * std::sin(cam_yaw), std::sin(elevation));
  const Pose T_world_cam = LookAt(eye, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ());

  PB_ASSIGN_OR_RETURN(std::unique_ptr<Renderer> renderer, CreateOffscreenRenderer());
  std::vector<CadModel> models;
  PB_ASSIGN_OR_RETURN(CadModel target_model, textures::MakeProduct(db.products, ObjectCategory(target), ObjectVariant(target)));
  models.push_back(std::move(target_model));
  for (int n : neighbours) {
    PB_ASSIGN_OR_RETURN(CadModel m, textures::MakeProduct(db.products, ObjectCategory(n), ObjectVariant(n)));
    trial.neighbours += (trial.neighbours.empty() ? "" : ";") + m.id;
    models.push_back(std::move(m));
  }
  // Products on the shelf: the target at the origin, neighbours alternating right and left, bottoms
  // aligned with the target's, the same orientation (fronts towards the catalogue camera).
  std::vector<RenderItem> items;
  const Eigen::Vector3d target_half = models[0].mesh->Bounds().sizes().cast<double>() / 2.0;
  double right = HalfExtent(target_half, lateral) + p_->gap_m, left = right;
  for (size_t k = 0; k < models.size(); ++k) {
    PB_ASSIGN_OR_RETURN(const MeshHandle h, renderer->Upload(*models[k].mesh));
    Pose T = Pose::Identity();
    if (k > 0) {
      const Eigen::Vector3d half = models[k].mesh->Bounds().sizes().cast<double>() / 2.0;
      const double e = HalfExtent(half, lateral);
      double& side = k % 2 == 1 ? right : left;
      const double offset = side + e;
      side += 2.0 * e + p_->gap_m;
      T.translation() = (k % 2 == 1 ? 1.0 : -1.0) * offset * lateral + Eigen::Vector3d(0, 0, half.z() - target_half.z());
    }
    items.push_back({h, T, static_cast<uint16_t>(kTargetId + k)});
  }
  // The board: thin, 1.2 x the target's height, covering `occlusion` of its width from its right edge.
  const double target_width = 2.0 * HalfExtent(target_half, lateral);
  const double target_front = HalfExtent(target_half, front);
  RenderOptions ro = p07::OnBackground(p_->background_grey);
  ro.mask = true;
  std::vector<ShelfView>& views = trial.views;
  // The methods' own extractor through their cache: the keypoints counted here are the ones they query.
  const std::shared_ptr<const Extractor<LocalFeatures>> extractor = WithCache<LocalFeatures>(
      std::make_shared<const LocalFeatureExtractor>(
          std::shared_ptr<const LocalFeatureDetector>(MakeOpenCvDetector(trained_->methods.front()->params().detector))),
      trained_->cache);
  double alone_pixels = 0;
  for (size_t c = 0; c < p_->conditions.size(); ++c) {
    const p07::ShelfCondition& cond = p_->conditions[c];
    std::vector<RenderItem> scene(items.begin(), items.begin() + 1 + cond.neighbours);
    if (cond.occlusion > 0) {
      const double width = cond.occlusion * target_width;
      const Mesh board_mesh = procedural::MakeBox(0.005, width, 2.4 * target_half.z());
      PB_ASSIGN_OR_RETURN(const MeshHandle board, renderer->Upload(board_mesh));
      Pose T = Pose::Identity();
      T.linear() = Eigen::AngleAxisd(base_yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      T.translation() = (target_front + kBoardGapM) * front + (0.5 * target_width - 0.5 * width) * lateral;
      scene.push_back({board, T, kBoardId});
    }
    PB_ASSIGN_OR_RETURN(RenderedView view, renderer->Render(K, T_world_cam, scene, ro));
    std::vector<int> pixels(models.size() + 1, 0);
    for (int v = 0; v < view.mask.height; ++v) {
      for (int u = 0; u < view.mask.width; ++u) {
        const uint16_t id = view.mask.at(u, v);
        if (id >= kTargetId && id < kTargetId + models.size()) ++pixels[id - kTargetId];
      }
    }
    ShelfView sv;
    sv.sample.id = trial_id + "/" + cond.name;
    PB_ASSIGN_OR_RETURN(sv.sample.rgb, ApplyCameraEffects(view.rgb, cond.effects,
                                                          StreamSeed(spec_.seed, sv.sample.id, "camera_effects")));
    if (cond.resolution_scale < 1.0) sv.sample.rgb = Downscaled(sv.sample.rgb, cond.resolution_scale);
    sv.sample.seed = StreamSeed(spec_.seed, sv.sample.id, "method");
    if (p_->cluster_purity) sv.mask = view.mask;
    if (cond.neighbours == 0 && cond.occlusion == 0) alone_pixels = pixels[0];
    sv.visible = pixels[0];  // divided by the unoccluded count below
    sv.in_view.push_back(models[0].id);
    for (int k = 1; k <= cond.neighbours; ++k) {
      if (pixels[static_cast<size_t>(k)] > 0) sv.in_view.push_back(models[static_cast<size_t>(k)].id);
    }
    PB_ASSIGN_OR_RETURN(const std::shared_ptr<const LocalFeatures> kp, extractor->Extract(sv.sample, nullptr));
    for (const Keypoint& k : kp->keypoints) {
      const Eigen::Vector2d at = InRenderedPixels(k.u, k.v, cond.resolution_scale);
      const int u = std::clamp(static_cast<int>(at.x()), 0, view.mask.width - 1);
      const int v = std::clamp(static_cast<int>(at.y()), 0, view.mask.height - 1);
      sv.target_keypoints += view.mask.at(u, v) == kTargetId;
    }
    views.push_back(std::move(sv));
  }
  // The reference of the visible share: the target alone (rendered here when no condition is).
  if (alone_pixels == 0) {
    std::vector<RenderItem> scene(items.begin(), items.begin() + 1);
    PB_ASSIGN_OR_RETURN(RenderedView view, renderer->Render(K, T_world_cam, scene, ro));
    for (uint16_t id : view.mask.data) alone_pixels += id == kTargetId;
  }
  for (ShelfView& v : views) v.visible = alone_pixels > 0 ? v.visible / alone_pixels : 0.0;
  return trial;
}

std::vector<ResultRow> ShelfPlan::RunTrial(size_t index, WorkerContext& context) const {
  const p07::ShelfRows& f = ShRows();
  const std::string& id = ids_[index];
  kit::TrialRows rows(id, {{f.target.key(), ObjectId(targets_[index])}});
  if (Status s = TrainCatalogue(context); !s.ok()) return rows.FailAll(Labels(), s.WithContext("training"));
  Result<ShelfTrial> trial = RenderViews(targets_[index], context.TrialId(id));
  if (!trial.ok()) return rows.FailAll(Labels(), trial.status());
  for (size_t m = 0; m < trained_->methods.size(); ++m) {
    ResultRow row = rows.Start(p_->catalogue.methods[m].spec.label);
    f.method_name.Set(&row, p_->catalogue.methods[m].spec.name);
    f.distance_m.Set(&row, trial->distance_m);
    f.yaw_deg.Set(&row, trial->yaw_deg);
    f.neighbours.Set(&row, trial->neighbours);
    const auto t0 = ShelfClock::now();
    for (size_t c = 0; c < p_->conditions.size(); ++c) {
      const ShelfView& v = trial->views[c];
      const std::string& name = p_->conditions[c].name;
      const p07::OduQueryDetail d = trained_->methods[m]->QueryDetailed(v.sample);
      if (!d.result.status.ok()) {
        kit::MarkFailed(&row, d.result.status, name);
        break;
      }
      // Rank of the target among the labels with evidence (0: not ranked); products in view found in
      // the top n, n = products in view.
      int rank = 0, found = 0;
      const size_t ranked = std::min(d.result.with_evidence, d.result.ranking.size());
      for (size_t k = 0; k < ranked; ++k) {
        const std::string& label = d.result.ranking[k].label;
        if (label == v.in_view.front() && rank == 0) rank = static_cast<int>(k) + 1;
        if (k < v.in_view.size() && std::find(v.in_view.begin(), v.in_view.end(), label) != v.in_view.end()) ++found;
      }
      f.rank.At(f.rank.prefix() + name).Set(&row, rank);
      const bool family_right = ranked > 0 && family_of_.at(d.result.ranking[0].label) == family_of_.at(v.in_view.front());
      f.family_top1.At(f.family_top1.prefix() + name).Set(&row, family_right ? 1.0 : 0.0);
      f.found.At(f.found.prefix() + name).Set(&row, double(found) / double(v.in_view.size()));
      f.in_view.At(f.in_view.prefix() + name).Set(&row, double(v.in_view.size()));
      f.visible.At(f.visible.prefix() + name).Set(&row, v.visible);
      f.target_keypoints.At(f.target_keypoints.prefix() + name).Set(&row, v.target_keypoints);
      f.keypoints.At(f.keypoints.prefix() + name).Set(&row, d.keypoints);
      f.clusters.At(f.clusters.prefix() + name).Set(&row, d.clusters_queried);
      if (p_->cluster_purity && !d.keypoint_cluster.empty()) {
        std::vector<perceptbench::p07::PointUv> uv = d.keypoint_uv;  // in the mask's (rendered) pixels
        for (perceptbench::p07::PointUv& q : uv) {
          const Eigen::Vector2d at = InRenderedPixels(q.u, q.v, p_->conditions[c].resolution_scale);
          q = {static_cast<float>(at.x()), static_cast<float>(at.y())};
        }
        const p07::ClusterPurity purity =
            p07::MeasureClusterPurity(uv, d.keypoint_cluster, trained_->methods[m]->params().s_cluster,
                                      v.mask, kTargetId, 1 + p_->conditions[c].neighbours);
        f.clustered_keypoints.At(f.clustered_keypoints.prefix() + name).Set(&row, purity.clustered);
        f.majority_keypoints.At(f.majority_keypoints.prefix() + name).Set(&row, purity.majority);
        f.merged_clusters.At(f.merged_clusters.prefix() + name).Set(&row, purity.merged);
        f.covered_products.At(f.covered_products.prefix() + name).Set(&row, purity.covered);
      }
    }
    f.query.Set(&row, std::chrono::duration<double, std::milli>(ShelfClock::now() - t0).count());
    rows.Add(std::move(row));
  }
  return rows.Take();
}

}  // namespace

Result<std::unique_ptr<PlannedExperiment>> PlanP07Shelf(const ExperimentSpec& spec, const FamilyContext& context) {
  auto params = std::make_unique<p07::ShelfParams>();
  PB_RETURN_IF_ERROR(p07::ReadShelfParams(spec, *context.methods, params.get()));
  return std::unique_ptr<PlannedExperiment>(new ShelfPlan(context.methods, spec, std::move(params)));
}

}  // namespace perceptbench::experiments
