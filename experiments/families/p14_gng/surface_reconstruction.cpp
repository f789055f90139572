#include "experiments/families/p14_gng/surface_reconstruction.h"

#include <algorithm>
#include <chrono>

#include "datasets/core/rng.h"
#include "datasets/image_png.h"
#include "datasets/procedural/cad_library.h"
#include "experiments/evaluators/nearest_neighbor.h"
#include "experiments/families/kit/mesh_folder_dataset.h"
#include "experiments/families/kit/trial_rows.h"
#include "experiments/families/p14_gng/surface_family.h"
#include "methods/register_builtin.h"
#include "renderers/sensors/kinect_model.h"
#include "renderers/views/organized_cloud.h"
#include "renderers/views/unproject.h"
#include "reports/text_format.h"

namespace perceptbench::experiments {
namespace {

using p14::Rows;
using p14::SurfaceParams;
using reports::ResultRow;
using Clock = std::chrono::steady_clock;

/// One trial's input: the noisy cloud handed to the methods and the ground truth it came from.
struct SurfaceInput {
  std::vector<Eigen::Vector3f> points;  // camera frame, metres, at most max_points
  double added_sigma_mm = 0;
  Sample sample;
  std::vector<Eigen::Vector3d> visible;  // ground truth: the noise-free render's points
  Mesh truth;                            // ground truth: the CAD mesh in the camera frame
};

void SetGroundTruth(const evaluators::SurfaceScore& score, bool with_quality, ResultRow* row) {
  const auto& f = Rows();
  f.accuracy_mm.Set(row, score.accuracy_mean_m * 1e3);
  f.accuracy_max_mm.Set(row, score.accuracy_max_m * 1e3);
  f.completeness_mm.Set(row, score.completeness_mean_m * 1e3);
  f.completeness_max_mm.Set(row, score.completeness_max_m * 1e3);
  f.chamfer_mm.Set(row, score.chamfer_m * 1e3);
  f.hausdorff_mm.Set(row, score.hausdorff_m * 1e3);
  f.coverage.Set(row, score.coverage);
  if (!with_quality) return;
  f.radius_ratio.Set(row, score.quality.mean_radius_ratio);
  f.min_angle_deg.Set(row, score.quality.mean_min_angle_deg);
  f.skinny_fraction.Set(row, score.quality.fraction_skinny);
}

class SurfaceReconstruction final : public PlannedExperiment {
 public:
  SurfaceReconstruction(std::shared_ptr<const Registries> methods, const ExperimentSpec& spec, SurfaceParams params)
      : spec_(spec), p_(std::move(params)), methods_(std::move(methods)) {
    row_methods_ = p_.methods;
    if (p_.score_input) row_methods_.push_back(MethodSpec{"-", p14::kInputLabel, {}});
    poses_ = SampleViews(p_.view).value();
    for (const auto& m : p_.methods) {
      reconstructors_.push_back(methods_->surface_reconstructors.Create(m.name, m.params).value());
    }
    PlanTrials();
  }

  const std::vector<std::string>& TrialIds() const override { return ids_; }

  std::vector<ResultRow> RunTrial(size_t index, WorkerContext& context) const override {
    const Trial& t = trials_[index];
    const p14::SurfaceRows& f = Rows();
    kit::TrialRows rows(ids_[index], {{f.category.key(), t.category}, {f.model.key(), t.model_id}, {f.group.key(), t.group}});
    SurfaceInput in;
    // Seeded by the trial id as the runner planned it (with a protocol sweep's prefix, "max_epochs=10/...").
    if (Status s = MakeInput(t, context.TrialId(ids_[index]), context, &in); !s.ok()) {
      for (const auto& m : row_methods_) {
        ResultRow row = StartRow(rows, m);
        kit::MarkFailed(&row, s);
        rows.Add(std::move(row));
      }
      return rows.Take();
    }
    Eigen::AlignedBox3f box;
    std::vector<Eigen::Vector3d> input_d;
    for (const auto& q : in.points) {
      box.extend(q);
      input_d.push_back(q.cast<double>());
    }
    const evaluators::NearestNeighborIndex input_index(input_d);
    const double diagonal = in.points.empty() ? 0.0 : double(box.diagonal().norm());
    for (size_t m = 0; m < p_.methods.size(); ++m) rows.Add(RunMethod(m, in, input_index, diagonal, rows, context));
    if (p_.score_input) rows.Add(ScoreInput(in, rows));
    return rows.Take();
  }

  Status Aggregate(const std::vector<ResultRow>& rows, reports::ExperimentReport* report) const override {
    PB_RETURN_IF_ERROR(p14::AggregateSurfaceRows(rows, {&p_, &row_methods_, &groups_}, report));
    if (p_.folder) kit::AddMeshFolderReport(*p_.folder, report);
    return Status::Ok();
  }

  const kit::RowSchema* RowFields() const override { return &Rows().schema; }
  std::optional<std::vector<std::string>> MetricNames() const override {
    return p14::SurfaceMetricNames({&p_, &row_methods_, &groups_});
  }

 private:
  struct Trial {
    std::string category;
    int variant;  // instance of the category
    size_t noise_index;
    std::string group;  // "added_sigma_mm=2", "" without added noise levels
    std::string model_id;
    const CadModel* folder_model;  // kind mesh_folder: the instance's model; null for procedural
  };

  void PlanTrials() {
    for (size_t n = 0; n < std::max<size_t>(1, p_.added_sigma_mm.size()); ++n) {
      const std::string group =
          p_.added_sigma_mm.empty() ? "" : "added_sigma_mm=" + reports::FormatGeneralC(p_.added_sigma_mm[n]);
      for (size_t c = 0; c < p_.categories.size(); ++c) {
        const std::string& category = p_.categories[c];
        const int instances = p_.folder ? int(p_.by_category[c].size()) : p_.instances_per_category;
        for (int v = 0; v < instances; ++v) {
          const CadModel* model = p_.folder ? &p_.folder->models[p_.by_category[c][v]].model : nullptr;
          const std::string id = model ? model->id : procedural::CadModelId(category, v);
          trials_.push_back(Trial{category, v, n, group, id, model});
          ids_.push_back((group.empty() ? "" : group + "/") + "model=" + id);
        }
      }
      groups_.push_back(group);
    }
  }

  ResultRow StartRow(const kit::TrialRows& rows, const MethodSpec& m) const {
    ResultRow row = rows.Start(m.label);
    Rows().method_name.Set(&row, m.name);
    return row;
  }

  static void SetInputValues(const SurfaceInput& in, ResultRow* row) {
    Rows().points.Set(row, double(in.points.size()));
    Rows().added_sigma_mm.Set(row, in.added_sigma_mm);
  }

  /// One partial view, sensor noise, added noise, at most max_points points. The data streams depend
  /// only on the instance, not on a protocol's sweep value (p14 Fig. 4 grows one network from one cloud)
  /// nor on the noise level: every level sees the same Kinect noise and subset, and the added noise is the same
  /// standard-normal draws scaled by its sigma (common random numbers), so a curve over the levels shows
  /// the effect of the level, not of a new draw.
  Status MakeInput(const Trial& t, const std::string& id, WorkerContext& context, SurfaceInput* in) const {
    PB_ASSIGN_OR_RETURN(CadModel model, t.folder_model ? Result<CadModel>(*t.folder_model)
                                                       : procedural::MakeCadModel(t.category, t.variant, spec_.seed));
    const Pose& T_obj_cam = poses_[t.variant % poses_.size()];
    RenderOptions ro;
    ro.normals = true;  // the Kinect model needs incidence angles
    ro.mask = false;
    PB_ASSIGN_OR_RETURN(
        RenderedView clean,
        context.RenderCached(model.id, *model.mesh, CameraIntrinsics::KinectV1(p_.width, p_.height), T_obj_cam, ro));
    const std::string& data_id = model.id;
    RenderedView noisy = clean;
    if (p_.noise != "none") {
      KinectNoiseParams noise;
      if (p_.noise == "gaussian") {
        noise.mode = KinectNoiseParams::Mode::kIsotropicGaussian;
        noise.gaussian_sigma_mm = p_.gaussian_sigma_mm;
      }
      PB_ASSIGN_OR_RETURN(noisy, ApplyKinectNoise(clean, noise, StreamSeed(spec_.seed, data_id, "kinect_noise")));
    }
    in->points = UnprojectValid(noisy);
    if (in->points.size() > size_t(p_.max_points)) {
      Rng rng(StreamSeed(spec_.seed, data_id, "subsample"));  // a uniform subset, kept in image order
      in->points = RandomSubset(in->points, p_.max_points, rng);
    }
    in->added_sigma_mm = p_.added_sigma_mm.empty() ? 0.0 : p_.added_sigma_mm[t.noise_index];
    if (in->added_sigma_mm > 0) {
      AddIsotropicNoise(in->points, in->added_sigma_mm * 1e-3, StreamSeed(spec_.seed, data_id, "added_noise"));
    }
    in->sample.id = id;
    in->sample.cloud = PointsToCloud(in->points);
    in->sample.seed = StreamSeed(spec_.seed, id, "method");
    if (!p_.ground_truth) return Status::Ok();
    // The object sits at the world origin and the camera at T_obj_cam: the mesh moves into the camera frame.
    for (const auto& q : UnprojectValid(clean)) in->visible.push_back(q.cast<double>());
    in->truth = *model.mesh;
    const Eigen::Isometry3f T_cam_obj = T_obj_cam.inverse().cast<float>();
    for (auto& v : in->truth.vertices) v = T_cam_obj * v;
    in->truth.normals.clear();
    return Status::Ok();
  }

  ResultRow RunMethod(size_t m, const SurfaceInput& in,
                      const evaluators::NearestNeighborIndex& input_index, double diagonal, const kit::TrialRows& rows,
                      WorkerContext& context) const {
    const auto& f = Rows();
    const MethodSpec& spec_m = p_.methods[m];
    ResultRow row = StartRow(rows, spec_m);
    SetInputValues(in, &row);
    const auto t0 = Clock::now();
    const ReconstructionResult r = reconstructors_[m]->Reconstruct(in.sample);
    f.reconstruct.Set(&row, std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    for (const auto& stage : r.times.stages) f.stage.At("stage." + stage.stage).Set(&row, stage.ms);
    if (!r.status.ok()) {
      kit::MarkFailed(&row, r.status);
      return row;
    }
    f.nodes.Set(&row, double(r.mesh.vertices.size()));
    f.edges.Set(&row, double(r.edges.size()));
    f.triangles.Set(&row, double(r.mesh.triangles.size()));
    // p14 Eq. 1 recomputed by the harness for every method: mean distance from each vertex to its
    // nearest input point (metres -> mm), and relative to the input's bounding-box diagonal.
    double eps = 0;
    for (const auto& v : r.mesh.vertices) eps += input_index.NearestDistance(v.cast<double>());
    eps = r.mesh.vertices.empty() ? 0.0 : eps / r.mesh.vertices.size();
    f.eps_mm.Set(&row, eps * 1e3);
    f.eps_rel.Set(&row, diagonal > 0 ? eps / diagonal : 0.0);
    RecordTraces(r, &row);
    if (p_.ground_truth) {
      auto score = evaluators::ScoreSurface(r.mesh, in.truth, in.visible, p_.score);
      if (!score.ok()) {
        kit::MarkFailed(&row, score.status(), "ground truth");
        return row;
      }
      SetGroundTruth(*score, true, &row);
    }
    if (p_.picture_methods.count(spec_m.label)) {
      auto path = Picture(context, r, in.points, spec_m.label, in.sample.id);
      f.picture.Set(&row, path.ok() ? *path : "");
      if (!path.ok()) row.message = "picture: " + path.status().message();
    }
    return row;
  }

  void RecordTraces(const ReconstructionResult& r, ResultRow* row) const {
    const auto& f = Rows();
    const auto& names = p14::TraceNames();
    for (size_t i = 0; i < names.size(); ++i) {
      auto it = r.traces.find(names[i]);
      if (it == r.traces.end() || it->second.empty()) continue;
      const std::vector<double>& trace = it->second;
      f.trace_final[i].Set(row, trace.back());
      for (int e : p_.trace_epochs) {
        f.trace_at[i].At(p14::EpochKey(names[i], e)).Set(row, trace[std::min<size_t>(e, trace.size()) - 1]);
      }
      if (names[i] == "eps_g") f.epochs.Set(row, double(trace.size()));
    }
  }

  /// The noisy input points scored as a vertex-only "reconstruction": what no denoising gives.
  ResultRow ScoreInput(const SurfaceInput& in, const kit::TrialRows& rows) const {
    ResultRow row = StartRow(rows, MethodSpec{"-", p14::kInputLabel, {}});
    SetInputValues(in, &row);
    Rows().nodes.Set(&row, double(in.points.size()));
    Mesh input_mesh;
    input_mesh.vertices = in.points;
    auto score = evaluators::ScoreSurface(input_mesh, in.truth, in.visible, p_.score);
    if (!score.ok()) {
      kit::MarkFailed(&row, score.status(), "ground truth");
    } else {
      SetGroundTruth(*score, false, &row);
    }
    return row;
  }

  /// The network picture as the trial's artifact "<label>.png"; returns its path for the row.
  Result<std::string> Picture(WorkerContext& context, const ReconstructionResult& r,
                              const std::vector<Eigen::Vector3f>& points, const std::string& label,
                              const std::string& sample_id) const {
    PB_ASSIGN_OR_RETURN(Renderer * renderer, context.GetRenderer());
    const Mesh scene = MakeGraphPictureMesh(r.mesh, r.edges, r.vertex_values,
                                            p_.picture_points ? points : std::vector<Eigen::Vector3f>{}, p_.picture);
    PB_ASSIGN_OR_RETURN(MeshHandle handle, context.UploadOnce("p14_picture/" + sample_id + "/" + label, scene));
    PB_ASSIGN_OR_RETURN(RgbImage image, RenderGraphPicture(*renderer, handle, scene, p_.picture));
    PB_ASSIGN_OR_RETURN(std::string png, EncodeRgbPng(image));
    return context.WriteArtifact(label + ".png", png);
  }

  ExperimentSpec spec_;
  SurfaceParams p_;
  std::shared_ptr<const Registries> methods_;
  std::vector<Pose> poses_;
  std::vector<MethodSpec> row_methods_;  // p_.methods (+ the input_points row)
  std::vector<std::unique_ptr<SurfaceReconstructor>> reconstructors_;  // one per p_.methods entry
  std::vector<Trial> trials_;
  std::vector<std::string> ids_;
  std::vector<std::string> groups_;  // distinct groups in plan order
};

}  // namespace

Result<std::unique_ptr<PlannedExperiment>> PlanSurfaceReconstruction(const ExperimentSpec& spec,
                                                                     const FamilyContext& context) {
  SurfaceParams params;
  PB_RETURN_IF_ERROR(p14::ReadSurfaceParams(spec, *context.methods, &params));
  return std::unique_ptr<PlannedExperiment>(new SurfaceReconstruction(context.methods, spec, std::move(params)));
}

}  // namespace perceptbench::experiments
