// The trials of the "p07_retrieval" family (p07_family.h): one camera view of one kitchen scene,
// Mode A candidates (plane + clusters of the Kinect cloud, projected to ROIs), every method queried
// on every ROI crop.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "datasets/core/rng.h"
#include "datasets/scenes/ground_truth.h"
#include "experiments/evaluators/detection_metrics.h"
#include "experiments/families/kit/trial_rows.h"
#include "experiments/families/method_specs.h"
#include "experiments/families/p07_odufinder/p07_family.h"
#include "experiments/families/p07_odufinder/p07_roi_geometry.h"
#include "experiments/runner/worker_context.h"
#include "methods/register_builtin.h"
#include "renderers/sensors/kinect_model.h"
#include "renderers/views/image_truth.h"
#include "renderers/views/organized_cloud.h"
#include "reports/text_format.h"

namespace perceptbench::experiments {
namespace {

using p07::Rows;
using reports::ResultRow;
using Clock = std::chrono::steady_clock;

/// Table III's learned copy of a method: Train learns the database, then adds the unknown objects'
/// documents (set before the first Train) with the method's own AddDocuments (the tree unchanged).
class LearningRetriever final : public ImageRetriever, public ExtractionCacheUser {
 public:
  explicit LearningRetriever(std::unique_ptr<ImageRetriever> inner) : inner_(std::move(inner)) {}
  std::string Name() const override { return inner_->Name(); }
  nlohmann::json ParamsJson() const override { return inner_->ParamsJson(); }
  void UseExtractionCache(std::shared_ptr<ExtractionCache> cache) override { HandExtractionCache(inner_.get(), cache); }
  /// The documents to learn; the first call wins (every worker renders the same ones).
  void SetDocuments(std::vector<LabeledSample> documents) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!has_documents_) documents_ = std::move(documents);
    has_documents_ = true;
  }
  Status Train(const std::vector<LabeledSample>& database) override {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!has_documents_) return InternalError(Name() + ": learned copy trained before its documents were set");
    PB_RETURN_IF_ERROR(inner_->Train(database));
    return inner_->AddDocuments(documents_);
  }
  RetrievalResult Query(const Sample& query) const override { return inner_->Query(query); }

 private:
  std::unique_ptr<ImageRetriever> inner_;
  std::mutex mutex_;
  bool has_documents_ = false;
  std::vector<LabeledSample> documents_;
};

/// One object ROI of a view: its crop and the object under it.
struct Roi {
  Sample sample;
  std::string truth;  // model id
  bool unknown_object = false;
  double iou = 0.0;   // of the unpadded ROI box with the truth's visible mask box
};


/// The crop [u0, u1] x [v0, v1] (inclusive) of `image`.
RgbImage Crop(const RgbImage& image, int u0, int v0, int u1, int v1) {
  RgbImage out(u1 - u0 + 1, v1 - v0 + 1, image.channels);
  for (int v = v0; v <= v1; ++v) {
    for (int u = u0; u <= u1; ++u) {
      for (int c = 0; c < image.channels; ++c) out.at(u - u0, v - v0, c) = image.at(u, v, c);
    }
  }
  return out;
}

class P07Plan final : public PlannedExperiment {
 public:
  P07Plan(std::shared_ptr<const Registries> methods, const ExperimentSpec& spec, std::unique_ptr<p07::P07Params> p)
      : spec_(spec), p_(std::move(p)), methods_(std::move(methods)) {
    std::vector<std::unique_ptr<ImageRetriever>> made;
    for (const MethodSpec& m : p_->db.methods) made.push_back(methods_->image_retrievers.Create(m.name, m.params).value());
    copies_ = p07::LearnedCopies(*p_);
    for (const p07::LearnedCopy& c : copies_) {
      const MethodSpec& m = p_->db.methods[c.method];
      learners_.push_back(new LearningRetriever(methods_->image_retrievers.Create(m.name, m.params).value()));
      made.push_back(std::unique_ptr<ImageRetriever>(learners_.back()));
    }
    for (size_t m = 0; m < p_->db.methods.size(); ++m) flagged_.push_back(std::make_unique<FlaggedSlot>());
    labels_ = p07::RowMethodLabels(*p_);
    trained_ = std::make_unique<retrieval::TrainedRetrievers>(p_->db, std::move(made), spec_.seed);
    trained_->CountKeypointsWith(methods_->local_features.Create("opencv_sift", nlohmann::json::object()).value());
    for (size_t s = 0; s < p_->scenes.size(); ++s) {
      for (int c = 0; c < p_->scenes[s].cameras; ++c) {
        trials_.push_back({s, c});
        char view[16];
        std::snprintf(view, sizeof(view), "%03d", c);
        ids_.push_back("scene=" + p_->scenes[s].name + "/view=" + view);
      }
    }
    for (size_t s = 0; s < p_->scenes.size(); ++s) scenes_.push_back(std::make_unique<SceneSlot>());
  }

  const std::vector<std::string>& TrialIds() const override { return ids_; }

  std::vector<ResultRow> RunTrial(size_t index, WorkerContext& context) const override {
    const Trial& t = trials_[index];
    const p07::P07Rows& f = Rows();
    kit::TrialRows rows(ids_[index], {{f.scene.key(), p_->scenes[t.scene].name}, {f.view.key(), std::to_string(t.camera)}});
    std::vector<Roi> rois;
    int segmented = 0;
    std::string note;
    if (Status s = MakeRois(t, context.TrialId(ids_[index]), context, &rois, &segmented, &note); !s.ok()) {
      return rows.FailAll(labels_, s);
    }
    for (size_t m = 0; m < labels_.size(); ++m) {
      ResultRow row = RunMethod(m, ids_[index], rois, context, rows);
      f.segmented_objects.Set(&row, segmented);
      if (!note.empty() && row.message.empty()) row.message = note;
      rows.Add(std::move(row));
    }
    return rows.Take();
  }

  Status Aggregate(const std::vector<ResultRow>& rows, reports::ExperimentReport* report) const override {
    return p07::AggregateP07Rows(rows, *p_, report);
  }
  const kit::RowSchema* RowFields() const override { return &Rows().schema; }
  std::optional<std::vector<std::string>> MetricNames() const override { return p07::P07MetricNames(*p_); }

 private:
  struct Trial {
    size_t scene;
    int camera;
  };
  struct SceneSlot {
    std::mutex mutex;
    bool done = false;
    Status status;
    std::vector<CadModel> models;  // the scene's objects, in its order
    Scene scene;
  };

  Result<std::vector<CadModel>> UnknownModels() const {
    std::lock_guard<std::mutex> lock(unknown_mutex_);
    if (!unknown_made_) {
      auto made = p07::MakeUnknownModels(*p_);
      unknown_status_ = made.status();
      if (made.ok()) unknown_ = std::move(made).value();
      unknown_made_ = true;
    }
    if (!unknown_status_.ok()) return unknown_status_;
    return unknown_;
  }

  /// The scene's models and arrangement, composed once (seeded by the scene's name).
  Result<const SceneSlot*> SceneOf(size_t s) const {
    SceneSlot& slot = *scenes_[s];
    std::lock_guard<std::mutex> lock(slot.mutex);
    if (slot.done) {
      if (!slot.status.ok()) return slot.status;
      return &slot;
    }
    slot.done = true;
    slot.status = ComposeScene(s, &slot);
    if (!slot.status.ok()) return slot.status;
    return &slot;
  }

  Status ComposeScene(size_t s, SceneSlot* slot) const {
    PB_ASSIGN_OR_RETURN(std::shared_ptr<const std::vector<CadModel>> library, trained_->Library());
    PB_ASSIGN_OR_RETURN(std::vector<CadModel> unknown, UnknownModels());
    for (const std::string& id : p_->scenes[s].objects) {
      const CadModel* m = FindModel(*library, id);
      if (m == nullptr) m = FindModel(unknown, id);
      if (m == nullptr) return NotFound("p07_retrieval: no model '" + id + "'");
      slot->models.push_back(*m);
    }
    TabletopSceneParams sp = p_->table;
    sp.num_cameras = p_->scenes[s].cameras;
    PB_ASSIGN_OR_RETURN(slot->scene, MakeTabletopScene(slot->models, sp, StreamSeed(spec_.seed, p_->scenes[s].name, "p07_scene")));
    return Status::Ok();
  }

  /// The in-hand documents of every unknown object (Table III (b), clean): the object alone, rendered
  /// from learn_views under the database lighting, labelled by its id.
  Result<std::vector<LabeledSample>> LearningDocuments(WorkerContext& context) const {
    PB_ASSIGN_OR_RETURN(std::vector<CadModel> unknown, UnknownModels());
    PB_ASSIGN_OR_RETURN(std::vector<Pose> poses, SampleViews(p_->learn_views));
    const RenderOptions ro = retrieval::ImageRenderOptions(p_->db.database_lighting);
    std::vector<LabeledSample> docs;
    for (const CadModel& m : unknown) {
      for (size_t v = 0; v < poses.size(); ++v) {
        PB_ASSIGN_OR_RETURN(RenderedView view, context.RenderCached(m.id, *m.mesh, CameraIntrinsics::KinectV1(p_->db.width, p_->db.height), poses[v], ro));
        LabeledSample s;
        s.label = m.id;
        s.sample.id = "learned/" + m.id + "/view_" + std::to_string(v);
        s.sample.rgb = std::move(view.rgb);
        s.sample.seed = StreamSeed(spec_.seed, "learned", "method");
        docs.push_back(std::move(s));
      }
    }
    return docs;
  }

  /// The paper's documents (Table III (a), contaminated): every ROI of an unknown object, over every
  /// view of every scene, that plain method `m` flags unknown, labelled by the object's id. These are the
  /// very crops the learned copy is then tested on. Computed once per method (the first caller renders
  /// and queries every view of the scenes that hold an unknown object; the others lend their threads and
  /// wait). `own_id`: the calling trial's own id (the runner's ids add the same protocol prefix to every
  /// trial of a plan).
  Result<std::vector<LabeledSample>> FlaggedViewDocuments(size_t m, const std::string& own_id,
                                                          WorkerContext& context) const;

  Status MakeRois(const Trial& t, const std::string& trial_id, WorkerContext& context, std::vector<Roi>* rois,
                  int* segmented, std::string* note) const;
  /// Method `m`'s row of the trial whose own id is `own_id`.
  ResultRow RunMethod(size_t m, const std::string& own_id, const std::vector<Roi>& rois, WorkerContext& context,
                      const kit::TrialRows& rows) const;

  /// The database's keypoint counts (TrainedRetrievers::DatabaseKeypoints) into the row.
  void SetDatabaseKeypoints(ResultRow* row) const {
    std::string by_category;
    for (const auto& [category, mean] : trained_->DatabaseKeypoints()) {
      if (category == "all") {
        Rows().database_keypoints.Set(row, mean);
      } else {
        by_category += (by_category.empty() ? "" : ";") + category + "=" + reports::FormatFixed(mean, 1);
      }
    }
    if (!by_category.empty()) Rows().database_keypoints_by_category.Set(row, by_category);
  }

  ExperimentSpec spec_;
  std::unique_ptr<p07::P07Params> p_;
  std::shared_ptr<const Registries> methods_;
  std::vector<p07::LearnedCopy> copies_;
  std::vector<LearningRetriever*> learners_;  // one per copies_ entry; owned by trained_, after the plain methods
  struct FlaggedSlot {
    RunOnce once;
    std::vector<LabeledSample> documents;
  };
  std::vector<std::unique_ptr<FlaggedSlot>> flagged_;  // per plain method
  std::vector<std::string> labels_;
  std::unique_ptr<retrieval::TrainedRetrievers> trained_;
  std::vector<std::unique_ptr<SceneSlot>> scenes_;
  mutable std::mutex unknown_mutex_;
  mutable bool unknown_made_ = false;
  mutable Status unknown_status_;
  mutable std::vector<CadModel> unknown_;
  std::vector<Trial> trials_;
  std::vector<std::string> ids_;
};

Status P07Plan::MakeRois(const Trial& t, const std::string& trial_id, WorkerContext& context, std::vector<Roi>* rois,
                         int* segmented, std::string* note) const {
  PB_ASSIGN_OR_RETURN(const SceneSlot* slot, SceneOf(t.scene));
  const Scene& scene = slot->scene;
  PB_ASSIGN_OR_RETURN(Renderer * renderer, context.GetRenderer());
  std::vector<RenderItem> items;
  for (const ObjectInstance& o : scene.objects) {
    PB_ASSIGN_OR_RETURN(MeshHandle h, context.UploadOnce(o.model_id, *FindModel(slot->models, o.model_id)->mesh));
    items.push_back({h, o.T_world_obj, o.instance_id});
  }
  const CadModel table = MakeTableModel(p_->table);
  PB_ASSIGN_OR_RETURN(MeshHandle table_handle, context.UploadOnce("p07_table", *table.mesh));
  items.push_back({table_handle, scene.supports[0].T_world_obj, scene.supports[0].instance_id});
  RenderOptions ro = retrieval::ImageRenderOptions(p_->db.database_lighting);
  ro.mask = true;
  ro.normals = true;  // the Kinect model needs incidence angles
  const CameraIntrinsics K = CameraIntrinsics::KinectV1(p_->db.width, p_->db.height);
  PB_ASSIGN_OR_RETURN(RenderedView clean, renderer->Render(K, scene.T_world_cams[t.camera], items, ro));
  PB_ASSIGN_OR_RETURN(RenderedView noisy, ApplyKinectNoise(clean, KinectNoiseParams{}, StreamSeed(spec_.seed, trial_id, "kinect_noise")));
  const auto cloud = ToOrganizedCloud(noisy);
  Result<TabletopSegmentation> seg = SegmentTabletop(cloud, p_->segmentation);
  if (!seg.ok()) {
    *note = "segmentation: " + seg.status().message();
    return Status::Ok();  // no candidate: the view has no ROI
  }
  // The objects' visible boxes (clean mask; index = instance id), and the pose error the clusters are
  // projected through.
  const std::vector<PixelBox> truth_box =
      p_->report_roi_iou ? InstanceBoxes(clean.mask, static_cast<uint16_t>(scene.objects.size())) : std::vector<PixelBox>{};
  const bool perturbed = p_->roi_extrinsic_rotation_deg > 0 || p_->roi_extrinsic_translation_m > 0;
  // Seeded by the view alone: every value of a sweep over the error's size shares its axis and direction.
  Rng extrinsic_rng(StreamSeed(spec_.seed, p_->scenes[t.scene].name + "/view=" + std::to_string(t.camera), "roi_extrinsic"));
  const Eigen::Isometry3d T_err = perturbed ? p07::DrawExtrinsicError(p_->roi_extrinsic_rotation_deg,
                                                                 p_->roi_extrinsic_translation_m, extrinsic_rng)
                                            : Eigen::Isometry3d::Identity();
  std::set<std::string> objects;
  for (size_t k = 0; k < seg->clusters.size(); ++k) {
    std::map<uint16_t, int> votes;
    PixelBox box;
    for (const int i : seg->clusters[k]) {
      const int u = i % K.width, v = i / K.width;
      ++votes[clean.mask.at(u, v)];
      if (!perturbed) {
        box.Extend(u, v);
        continue;
      }
      const pcl::PointXYZRGB& pt = cloud.points[static_cast<size_t>(i)];
      const Eigen::Vector3d q = T_err * Eigen::Vector3d(pt.x, pt.y, pt.z);
      if (!(q.z() > 0)) continue;
      const Eigen::Vector2d uv = K.Project(q);
      box.Extend(static_cast<int>(std::floor(uv.x() + 0.5)), static_cast<int>(std::floor(uv.y() + 0.5)));
    }
    const auto best = std::max_element(votes.begin(), votes.end(), [](auto& a, auto& b) { return a.second < b.second; });
    const int id = best->first;
    if (id < 1 || id > static_cast<int>(scene.objects.size())) continue;  // table or background remnant
    Roi roi;
    // Clipped to the image; a box projected off it keeps a one-pixel sliver at its border (a ROI
    // without the object, IoU 0).
    const bool off_image = box.empty() || box.u_max < 0 || box.v_max < 0 || box.u_min >= K.width || box.v_min >= K.height;
    box.u_min = std::clamp(box.u_min, 0, K.width - 1), box.u_max = std::clamp(box.u_max, box.u_min, K.width - 1);
    box.v_min = std::clamp(box.v_min, 0, K.height - 1), box.v_max = std::clamp(box.v_max, box.v_min, K.height - 1);
    if (p_->report_roi_iou && !off_image) {
      const PixelBox& t = truth_box[static_cast<size_t>(id)];
      roi.iou = evaluators::IntersectionOverUnion(
          evaluators::FromInclusivePixels(box.u_min, box.v_min, box.u_max, box.v_max),
          evaluators::FromInclusivePixels(t.u_min, t.v_min, t.u_max, t.v_max));
    }
    const int pad = p_->roi_padding_px;
    roi.truth = scene.objects[id - 1].model_id;
    roi.unknown_object = roi.truth.rfind("unknown_", 0) == 0;
    roi.sample.rgb = Crop(noisy.rgb, std::max(0, box.u_min - pad), std::max(0, box.v_min - pad),
                          std::min(K.width - 1, box.u_max + pad), std::min(K.height - 1, box.v_max + pad));
    roi.sample.id = trial_id + "/roi_" + std::to_string(k);
    roi.sample.seed = StreamSeed(spec_.seed, roi.sample.id, "method");
    objects.insert(roi.truth);
    rois->push_back(std::move(roi));
  }
  *segmented = static_cast<int>(objects.size());
  return Status::Ok();
}

Result<std::vector<LabeledSample>> P07Plan::FlaggedViewDocuments(size_t m, const std::string& own_id,
                                                                WorkerContext& context) const {
  // The runner's id of a trial is the plan's protocol prefix (possibly empty) + its own id.
  const std::string& planned = context.TrialId(own_id);
  const std::string prefix = planned.substr(0, planned.size() - std::min(planned.size(), own_id.size()));
  FlaggedSlot& slot = *flagged_[m];
  PB_RETURN_IF_ERROR(slot.once.Run(
      [&]() -> Status {
        PB_ASSIGN_OR_RETURN(const ImageRetriever* method, trained_->Trained(m, context));
        std::vector<LabeledSample> docs;
        for (size_t i = 0; i < trials_.size(); ++i) {
          const std::vector<std::string>& objects = p_->scenes[trials_[i].scene].objects;
          if (std::none_of(objects.begin(), objects.end(), [](const std::string& id) { return id.rfind("unknown_", 0) == 0; })) {
            continue;
          }
          PB_RETURN_IF_ERROR(context.stop().Check("collecting the flagged views"));
          std::vector<Roi> rois;
          int segmented = 0;
          std::string note;
          // The trial's own id: the same noise, clusters and crops as its rows.
          PB_RETURN_IF_ERROR(MakeRois(trials_[i], prefix + ids_[i], context, &rois, &segmented, &note));
          for (Roi& roi : rois) {
            if (!roi.unknown_object) continue;
            const RetrievalResult r = method->Query(roi.sample);
            PB_RETURN_IF_ERROR(r.status);
            if (!r.unknown && !r.TopLabel().empty()) continue;  // named (wrongly): not flagged, not learnt
            LabeledSample doc;
            doc.label = roi.truth;
            doc.sample = std::move(roi.sample);
            docs.push_back(std::move(doc));
          }
        }
        slot.documents = std::move(docs);
        return Status::Ok();
      },
      context.stop()));
  return slot.documents;
}

ResultRow P07Plan::RunMethod(size_t m, const std::string& own_id, const std::vector<Roi>& rois,
                             WorkerContext& context, const kit::TrialRows& rows) const {
  const p07::P07Rows& f = Rows();
  const size_t plain = p_->db.methods.size();
  const bool learned = m >= plain;
  ResultRow row = rows.Start(labels_[m]);
  f.method_name.Set(&row, learned ? learners_[m - plain]->Name() : p_->db.methods[m].name);
  if (learned) {
    const p07::LearnedCopy& copy = copies_[m - plain];
    Result<std::vector<LabeledSample>> docs = copy.source == p07::LearnSource::kInHand
                                                  ? LearningDocuments(context)
                                                  : FlaggedViewDocuments(copy.method, own_id, context);
    if (!docs.ok()) {
      kit::MarkFailed(&row, docs.status(), "learning");
      return row;
    }
    learners_[m - plain]->SetDocuments(std::move(docs).value());
  }
  Result<const ImageRetriever*> method = trained_->Trained(m, context);
  if (!method.ok()) {
    kit::MarkFailed(&row, method.status(), "training");
    return row;
  }
  SetDatabaseKeypoints(&row);
  int correct = 0, top1 = 0, unknown_rois = 0, unknown_flagged = 0, known_flagged = 0, learnt_rois = 0, learnt_named = 0;
  std::string outcomes;
  const auto t0 = Clock::now();
  for (const Roi& roi : rois) {
    const RetrievalResult r = (*method)->Query(roi.sample);
    if (!r.status.ok()) {
      kit::MarkFailed(&row, r.status);
      return row;
    }
    const std::string predicted = r.unknown || r.TopLabel().empty() ? "unknown" : r.TopLabel();
    // An unknown object is right when flagged; once learned, when named.
    const bool still_unknown = roi.unknown_object && !learned;
    const std::string expected = still_unknown ? "unknown" : roi.truth;
    correct += predicted == expected;
    unknown_rois += still_unknown;
    unknown_flagged += still_unknown && predicted == "unknown";
    known_flagged += !still_unknown && predicted == "unknown";
    top1 += !still_unknown && r.TopLabel() == roi.truth;
    learnt_rois += learned && roi.unknown_object;
    learnt_named += learned && roi.unknown_object && predicted == roi.truth;
    outcomes += (outcomes.empty() ? "" : ";") + roi.truth + ">" + predicted +
                (predicted == r.TopLabel() ? "" : "(" + r.TopLabel() + ")");
  }
  f.query.Set(&row, std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  f.rois.Set(&row, double(rois.size()));
  f.rois_correct.Set(&row, correct);
  f.rois_top1.Set(&row, top1);
  f.unknown_rois.Set(&row, unknown_rois);
  f.unknown_flagged.Set(&row, unknown_flagged);
  f.known_flagged_unknown.Set(&row, known_flagged);
  if (learned) {
    f.learnt_rois.Set(&row, learnt_rois);
    f.learnt_named.Set(&row, learnt_named);
  }
  f.view_failed.Set(&row, rois.empty() || correct < static_cast<int>(rois.size()) ? 1.0 : 0.0);
  if (p_->report_roi_iou) {
    double iou_sum = 0;
    int iou_50 = 0;
    for (const Roi& roi : rois) iou_sum += roi.iou, iou_50 += roi.iou >= 0.5;
    f.roi_iou_sum.Set(&row, iou_sum);
    f.rois_iou_50.Set(&row, iou_50);
  }
  f.outcomes.Set(&row, outcomes);
  return row;
}

}  // namespace

Result<std::unique_ptr<PlannedExperiment>> PlanP07Retrieval(const ExperimentSpec& spec, const FamilyContext& context) {
  auto params = std::make_unique<p07::P07Params>();
  PB_RETURN_IF_ERROR(p07::ReadP07Params(spec, *context.methods, params.get()));
  return std::unique_ptr<PlannedExperiment>(new P07Plan(context.methods, spec, std::move(params)));
}

}  // namespace perceptbench::experiments
