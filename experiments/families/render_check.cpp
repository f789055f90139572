#include "experiments/families/render_check.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "datasets/procedural/cad_library.h"
#include "datasets/raycast/ray_caster.h"
#include "experiments/evaluators/timing_stats.h"
#include "experiments/families/spec_readers.h"
#include "renderers/views/organized_cloud.h"
#include "renderers/views/view_sampling.h"
#include "reports/text_format.h"

namespace perceptbench::experiments {
namespace {

using reports::FormatFixedC;
using reports::ResultRow;
using Clock = std::chrono::steady_clock;

double MsSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

struct RenderCheckParams {
  std::vector<std::string> categories;   // default: every indoor category of the library
  int instances_per_category = 1;
  ViewSamplingParams views;              // default: icosahedron vertices, level 1 (42 views, paper p01)
  int width = 150, height = 150;         // pixels; 150x150 is the throughput goal's size (issue 3)
  double depth_tolerance_mm = 0.5;       // a co-valid pixel "agrees" within this (issue 3 "Done when")
};

Status ReadParams(const ExperimentSpec& spec, RenderCheckParams* p) {
  const ConfigNode& root = spec.root;
  PB_ASSIGN_OR_RETURN(ConfigNode dataset, root.Child("dataset"));
  std::string kind = "procedural";
  PB_RETURN_IF_ERROR(dataset.Read("kind", &kind));
  if (kind != "procedural") return dataset.Child("kind").value().Error("render_check supports dataset kind 'procedural' only");
  p->categories = procedural::CadCategories(procedural::CadEnvironment::kIndoor);
  if (auto categories = dataset.OptionalChild("categories")) {
    PB_ASSIGN_OR_RETURN(p->categories, ReadCategories(*categories));
  }
  PB_RETURN_IF_ERROR(dataset.Read("instances_per_category", &p->instances_per_category, 1, 1000));
  p->views.kind = ViewKind::kIcosahedronVertices;
  p->views.subdivision_level = 1;
  p->views.radius_m = 1.0;
  if (auto views = root.OptionalChild("views")) PB_RETURN_IF_ERROR(ReadViewSampling(*views, &p->views));
  if (auto camera = root.OptionalChild("camera")) PB_RETURN_IF_ERROR(ReadCameraSize(*camera, &p->width, &p->height));
  if (auto checks = root.OptionalChild("checks")) {
    PB_RETURN_IF_ERROR(checks->Read("depth_tolerance_mm", &p->depth_tolerance_mm, 0.0, 1000.0));
  }
  return Status::Ok();
}

class RenderCheck final : public PlannedExperiment {
 public:
  RenderCheck(const ExperimentSpec& spec, RenderCheckParams params) : spec_(spec), params_(std::move(params)) {
    for (const auto& category : params_.categories) {
      for (int v = 0; v < params_.instances_per_category; ++v) {
        models_.emplace_back(category, v);
        ids_.push_back("model=" + category + "_" + std::to_string(v));
      }
    }
  }

  const std::vector<std::string>& TrialIds() const override { return ids_; }

  std::vector<ResultRow> RunTrial(size_t index, WorkerContext& context) const override {
    ResultRow row;
    row.trial_id = ids_[index];
    row.method = "osmesa";
    auto fail = [&](const Status& s) {
      row.status = reports::RowStatus::kFailed;
      row.message = s.message();
      return std::vector<ResultRow>{row};
    };
    const auto& [category, variant] = models_[index];
    auto model = procedural::MakeCadModel(category, variant, spec_.seed);
    if (!model.ok()) return fail(model.status());
    row.labels["model"] = model->id;
    row.labels["category"] = category;
    const Mesh& mesh = *model->mesh;
    auto handle = context.UploadOnce(model->id, mesh);
    if (!handle.ok()) return fail(handle.status());
    auto renderer = context.GetRenderer();
    if (!renderer.ok()) return fail(renderer.status());
    auto caster = RayCaster::Build({{&mesh, Pose::Identity()}}, {1});
    if (!caster.ok()) return fail(caster.status());
    auto views = SampleViews(params_.views);
    if (!views.ok()) return fail(views.status());
    const CameraIntrinsics intrinsics = CameraIntrinsics::KinectV1(params_.width, params_.height);
    RenderOptions options;
    options.rgb = true;
    options.mask = false;

    std::vector<double> abs_err_mm, view_ms;
    pcl::PointCloud<pcl::PointXYZRGB> cloud;  // reused: the timed path includes unprojection into it
    size_t agree = 0, total = 0;
    for (const Pose& T_obj_cam : *views) {
      std::vector<double> repeat_ms;
      RenderedView view;
      for (int r = 0; r < spec_.repeats; ++r) {
        const auto t0 = Clock::now();
        auto rendered = (*renderer)->Render(intrinsics, T_obj_cam, {RenderItem{*handle, Pose::Identity(), 1}}, options);
        if (!rendered.ok()) return fail(rendered.status());
        ToOrganizedCloud(*rendered, &cloud);
        repeat_ms.push_back(MsSince(t0));
        if (cloud.size() != size_t(intrinsics.width) * intrinsics.height) {
          return fail(InternalError("organized cloud has the wrong size"));
        }
        view = std::move(rendered).value();
      }
      view_ms.push_back(evaluators::Median(repeat_ms));
      const DepthImage reference = RayCastDepth(*caster, intrinsics, T_obj_cam);
      for (size_t i = 0; i < reference.data.size(); ++i) {
        const float a = view.depth.data[i], b = reference.data[i];
        ++total;
        if ((a > 0) != (b > 0)) continue;
        ++agree;
        if (a > 0) abs_err_mm.push_back(std::abs(double(a) - double(b)) * 1000.0);
      }
    }
    const double within = std::count_if(abs_err_mm.begin(), abs_err_mm.end(),
                                        [&](double e) { return e <= params_.depth_tolerance_mm; });
    row.values["views"] = views->size();
    row.values["triangles"] = mesh.triangles.size();
    row.values["covalid_pixels"] = abs_err_mm.size();
    row.values["pixel_agreement"] = total ? double(agree) / total : 0.0;
    row.values["depth_within_tolerance"] = abs_err_mm.empty() ? 0.0 : within / abs_err_mm.size();
    row.values["depth_error_mean_mm"] = abs_err_mm.empty() ? 0.0 : evaluators::Mean(abs_err_mm);
    row.values["depth_error_max_mm"] = abs_err_mm.empty() ? 0.0 : *std::max_element(abs_err_mm.begin(), abs_err_mm.end());
    row.timings_ms["view_median"] = evaluators::Median(view_ms);
    row.timings_ms["view_p90"] = evaluators::P90(view_ms);
    if (abs_err_mm.empty()) return fail(InvalidInput(model->id + ": no pixel saw the model from any view"));
    return {row};
  }

  Status Aggregate(const std::vector<ResultRow>& rows, reports::ExperimentReport* report) const override {
    std::vector<double> err_max, agreement, within, view_ms;
    reports::Table table{"per_model", "Depth agreement with analytic ray casting, per model",
                         {"model", "category", "triangles", "views", "pixel_agreement", "depth_within_tolerance",
                          "depth_error_mean_mm", "depth_error_max_mm", "ms_per_view"}, {}};
    reports::BarChartFigure bars{"ms_per_view", "Render + read-back + unprojection time per view (median, p90 whisker)",
                                 "ms per view", {}, {}, {}};
    for (const auto& r : rows) {
      if (r.status != reports::RowStatus::kOk) continue;
      err_max.push_back(r.values.at("depth_error_max_mm"));
      agreement.push_back(r.values.at("pixel_agreement"));
      within.push_back(r.values.at("depth_within_tolerance"));
      view_ms.push_back(r.timings_ms.at("view_median"));
      table.rows.push_back({r.labels.at("model"), r.labels.at("category"), FormatFixedC(r.values.at("triangles"), 0),
                            FormatFixedC(r.values.at("views"), 0), FormatFixedC(r.values.at("pixel_agreement"), 5),
                            FormatFixedC(r.values.at("depth_within_tolerance"), 5), FormatFixedC(r.values.at("depth_error_mean_mm"), 5),
                            FormatFixedC(r.values.at("depth_error_max_mm"), 4), FormatFixedC(r.timings_ms.at("view_median"), 3)});
      bars.labels.push_back(r.labels.at("model"));
      bars.values.push_back(r.timings_ms.at("view_median"));
      bars.upper.push_back(r.timings_ms.at("view_p90"));
    }
    if (err_max.empty()) return InvalidInput(spec_.id + ": every trial failed; nothing to aggregate");
    using reports::Direction;
    auto metric = [&](const std::string& name, double value, Direction d, bool timing = false) {
      reports::Metric m;
      m.name = name;
      m.value = value;
      m.direction = d;
      m.is_timing = timing;
      report->metrics.push_back(m);
    };
    metric("depth_within_tolerance_min", *std::min_element(within.begin(), within.end()), Direction::kHigherIsBetter);
    metric("pixel_agreement_min", *std::min_element(agreement.begin(), agreement.end()), Direction::kHigherIsBetter);
    metric("depth_error_max_mm", *std::max_element(err_max.begin(), err_max.end()), Direction::kLowerIsBetter);
    const double ms = evaluators::Median(view_ms);
    metric("ms_per_view_median", ms, Direction::kLowerIsBetter, true);
    metric("views_per_second", 1000.0 / ms, Direction::kHigherIsBetter, true);
    report->tables.push_back(std::move(table));
    report->bar_charts.push_back(std::move(bars));
    return Status::Ok();
  }

 private:
  ExperimentSpec spec_;
  RenderCheckParams params_;
  std::vector<std::pair<std::string, int>> models_;
  std::vector<std::string> ids_;
};

}  // namespace

Result<std::unique_ptr<PlannedExperiment>> PlanRenderCheck(const ExperimentSpec& spec, const FamilyContext& context) {
  RenderCheckParams params;
  PB_RETURN_IF_ERROR(ReadParams(spec, &params));
  return std::unique_ptr<PlannedExperiment>(new RenderCheck(spec, std::move(params)));
}

}  // namespace perceptbench::experiments
