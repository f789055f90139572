#include "experiments/families/render_check.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "datasets/procedural/cad_library.h"
#include "datasets/raycast/ray_caster.h"
#include "experiments/evaluators/timing_stats.h"
#include "experiments/families/kit/metric_sink.h"
#include "experiments/families/kit/row_index.h"
#include "experiments/families/kit/row_schema.h"
#include "experiments/families/kit/trial_rows.h"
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

// Every column of the family's rows.
struct RenderCheckRows {
  kit::RowSchema schema;
  kit::LabelField model = schema.Label("model", "the CAD model id");
  kit::LabelField category = schema.Label("category", "the CAD model's category");
  kit::ValueField views = schema.Value("views", "views", "viewpoints rendered");
  kit::ValueField triangles = schema.Value("triangles", "triangles", "triangles of the mesh");
  kit::ValueField covalid_pixels = schema.Value("covalid_pixels", "pixels", "pixels with depth in both the render and the ray cast");
  kit::ValueField pixel_agreement = schema.Value("pixel_agreement", "", "fraction of pixels where render and ray cast agree on having depth");
  kit::ValueField depth_within_tolerance = schema.Value("depth_within_tolerance", "", "fraction of co-valid pixels within checks.depth_tolerance_mm");
  kit::ValueField depth_error_mean_mm = schema.Value("depth_error_mean_mm", "mm", "mean |render - ray cast| depth over co-valid pixels");
  kit::ValueField depth_error_max_mm = schema.Value("depth_error_max_mm", "mm", "largest |render - ray cast| depth over co-valid pixels");
  kit::TimingField view_median = schema.Timing("view_median", "render + read-back + unprojection per view, median over views");
  kit::TimingField view_p90 = schema.Timing("view_p90", "the same, 90th percentile over views");
};

const RenderCheckRows& Rows() {
  static const RenderCheckRows kRows;
  return kRows;
}

// Render-vs-ray-cast comparison of one model over every view.
struct DepthAgreement {
  std::vector<double> abs_err_mm;  // |render - ray cast| per co-valid pixel, mm
  std::vector<double> view_ms;     // per view: median over repeats of render + read-back + unprojection
  size_t agree = 0, total = 0;     // pixels agreeing on having depth / all pixels
};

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
  const kit::RowSchema* RowFields() const override { return &Rows().schema; }

  std::vector<ResultRow> RunTrial(size_t index, WorkerContext& context) const override {
    const RenderCheckRows& f = Rows();
    kit::TrialRows rows(ids_[index], {});
    ResultRow row = rows.Start("osmesa");
    auto fail = [&](const Status& s) {
      kit::MarkFailed(&row, s);
      return std::vector<ResultRow>{row};
    };
    const auto& [category, variant] = models_[index];
    auto model = procedural::MakeCadModel(category, variant, spec_.seed);
    if (!model.ok()) return fail(model.status());
    f.model.Set(&row, model->id);
    f.category.Set(&row, category);
    auto views = SampleViews(params_.views);
    if (!views.ok()) return fail(views.status());
    auto compared = Compare(context, *model, *views);
    if (!compared.ok()) return fail(compared.status());
    const std::vector<double>& err = compared->abs_err_mm;
    const double within =
        std::count_if(err.begin(), err.end(), [&](double e) { return e <= params_.depth_tolerance_mm; });
    f.views.Set(&row, views->size());
    f.triangles.Set(&row, model->mesh->triangles.size());
    f.covalid_pixels.Set(&row, err.size());
    f.pixel_agreement.Set(&row, compared->total ? double(compared->agree) / compared->total : 0.0);
    f.depth_within_tolerance.Set(&row, err.empty() ? 0.0 : within / err.size());
    f.depth_error_mean_mm.Set(&row, err.empty() ? 0.0 : evaluators::Mean(err));
    f.depth_error_max_mm.Set(&row, err.empty() ? 0.0 : *std::max_element(err.begin(), err.end()));
    f.view_median.Set(&row, evaluators::Median(compared->view_ms));
    f.view_p90.Set(&row, evaluators::P90(compared->view_ms));
    if (err.empty()) return fail(InvalidInput(model->id + ": no pixel saw the model from any view"));
    return {row};
  }

  Status Aggregate(const std::vector<ResultRow>& rows, reports::ExperimentReport* report) const override {
    const RenderCheckRows& f = Rows();
    const kit::RowIndex index(rows);
    const kit::RowRefs& ok = index.Ok("osmesa");
    if (ok.empty()) return InvalidInput(spec_.id + ": every trial failed; nothing to aggregate");
    std::vector<double> err_max, agreement, within, view_ms;
    reports::Table table{"per_model", "Depth agreement with analytic ray casting, per model",
                         {"model", "category", "triangles", "views", "pixel_agreement", "depth_within_tolerance",
                          "depth_error_mean_mm", "depth_error_max_mm", "ms_per_view"}, {}};
    reports::BarChartFigure bars{"ms_per_view", "Render + read-back + unprojection time per view (median, p90 whisker)",
                                 "ms per view", {}, {}, {}};
    for (const ResultRow* r : ok) {
      err_max.push_back(*f.depth_error_max_mm.Get(*r));
      agreement.push_back(*f.pixel_agreement.Get(*r));
      within.push_back(*f.depth_within_tolerance.Get(*r));
      view_ms.push_back(*f.view_median.Get(*r));
      table.rows.push_back({f.model.Get(*r), f.category.Get(*r), FormatFixedC(*f.triangles.Get(*r), 0),
                            FormatFixedC(*f.views.Get(*r), 0), FormatFixedC(agreement.back(), 5),
                            FormatFixedC(within.back(), 5), FormatFixedC(*f.depth_error_mean_mm.Get(*r), 5),
                            FormatFixedC(err_max.back(), 4), FormatFixedC(view_ms.back(), 3)});
      bars.labels.push_back(f.model.Get(*r));
      bars.values.push_back(view_ms.back());
      bars.upper.push_back(*f.view_p90.Get(*r));
    }
    using reports::Direction;
    kit::MetricSink sink(report);
    sink.Add("depth_within_tolerance_min", *std::min_element(within.begin(), within.end()), Direction::kHigherIsBetter);
    sink.Add("pixel_agreement_min", *std::min_element(agreement.begin(), agreement.end()), Direction::kHigherIsBetter);
    sink.Add("depth_error_max_mm", *std::max_element(err_max.begin(), err_max.end()), Direction::kLowerIsBetter);
    const double ms = evaluators::Median(view_ms);
    sink.AddTiming("ms_per_view_median", ms, Direction::kLowerIsBetter);
    sink.AddTiming("views_per_second", 1000.0 / ms, Direction::kHigherIsBetter);
    report->tables.push_back(std::move(table));
    report->bar_charts.push_back(std::move(bars));
    return Status::Ok();
  }

 private:
  // Renders `model` from every view (`spec_.repeats` times each, timed) and compares each depth
  // image with the analytic ray cast of the same mesh.
  Result<DepthAgreement> Compare(WorkerContext& context, const CadModel& model, const std::vector<Pose>& views) const {
    const Mesh& mesh = *model.mesh;
    PB_ASSIGN_OR_RETURN(auto handle, context.UploadOnce(model.id, mesh));
    PB_ASSIGN_OR_RETURN(auto renderer, context.GetRenderer());
    auto caster = RayCaster::Build({{&mesh, Pose::Identity()}}, {1});  // used in place (not moved out)
    if (!caster.ok()) return caster.status();
    const CameraIntrinsics intrinsics = CameraIntrinsics::KinectV1(params_.width, params_.height);
    RenderOptions options;
    options.rgb = true;
    options.mask = false;
    DepthAgreement out;
    pcl::PointCloud<pcl::PointXYZRGB> cloud;  // reused: the timed path includes unprojection into it
    for (const Pose& T_obj_cam : views) {
      std::vector<double> repeat_ms;
      RenderedView view;
      for (int r = 0; r < spec_.repeats; ++r) {
        const auto t0 = Clock::now();
        PB_ASSIGN_OR_RETURN(RenderedView rendered,
                            renderer->Render(intrinsics, T_obj_cam, {RenderItem{handle, Pose::Identity(), 1}}, options));
        ToOrganizedCloud(rendered, &cloud);
        repeat_ms.push_back(MsSince(t0));
        if (cloud.size() != size_t(intrinsics.width) * intrinsics.height) {
          return InternalError("organized cloud has the wrong size");
        }
        view = std::move(rendered);
      }
      out.view_ms.push_back(evaluators::Median(repeat_ms));
      const DepthImage reference = RayCastDepth(*caster, intrinsics, T_obj_cam);
      for (size_t i = 0; i < reference.data.size(); ++i) {
        const float a = view.depth.data[i], b = reference.data[i];
        ++out.total;
        if ((a > 0) != (b > 0)) continue;
        ++out.agree;
        if (a > 0) out.abs_err_mm.push_back(std::abs(double(a) - double(b)) * 1000.0);
      }
    }
    return out;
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
