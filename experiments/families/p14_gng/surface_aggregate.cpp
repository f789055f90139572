// The report of the "surface_reconstruction" family: headline metrics per (group, method), the summary
// table, the traces at the recorded epochs (p14 Fig. 3), the added noise level (beyond the paper) and
// the network pictures (Figs. 4-6). A swept method param (Fig. 4) is protocol.sweep's
// (experiments/protocols/protocol_plan.h): it aggregates each value's rows here and draws the curves.
#include <map>

#include "experiments/families/kit/group_summaries.h"
#include "experiments/families/kit/row_index.h"
#include "experiments/families/kit/trace_summaries.h"
#include "experiments/families/p14_gng/surface_family.h"
#include "reports/text_format.h"

namespace perceptbench::experiments::p14 {

SurfaceRows::SurfaceRows()
    : method_name(schema.Label("method_name", "registered method name (the method column is its label)")),
      category(schema.Label("category", "procedural CAD category")),
      model(schema.Label("model", "CAD model id (category + instance)")),
      group(schema.Label("group", "trial group: the added noise level, '' without one")),
      picture(schema.Artifact("picture", "PNG of the reconstructed network (pictures.methods), a per-trial artifact")),
      points(schema.Value("points", "points", "input points handed to the method")),
      added_sigma_mm(schema.Value("added_sigma_mm", "mm", "isotropic noise added on top of the sensor model")),
      nodes(schema.Value("nodes", "vertices", "vertices (neurons) of the reconstruction")),
      edges(schema.Value("edges", "edges", "edges of the reconstruction")),
      triangles(schema.Value("triangles", "triangles", "triangles of the reconstruction")),
      eps_mm(schema.Value("eps_mm", "mm", "p14 Eq. 1: mean vertex to nearest input point distance")),
      eps_rel(schema.Value("eps_rel", "fraction", "eps over the input's bounding-box diagonal")),
      epochs(schema.Value("epochs", "epochs", "epochs the method ran (length of its eps_g trace)")),
      accuracy_mm(schema.Value("accuracy_mm", "mm", "mean distance, reconstruction to the visible true surface")),
      accuracy_max_mm(schema.Value("accuracy_max_mm", "mm", "max distance, reconstruction to the true surface")),
      completeness_mm(
          schema.Value("completeness_mm", "mm", "mean distance, visible true points to the reconstruction")),
      completeness_max_mm(schema.Value("completeness_max_mm", "mm", "max distance, true points to the reconstruction")),
      chamfer_mm(schema.Value("chamfer_mm", "mm", "(mean accuracy + mean completeness) / 2")),
      hausdorff_mm(schema.Value("hausdorff_mm", "mm", "symmetric Hausdorff distance on the samples")),
      coverage(schema.Value("coverage", "fraction", "visible true points within the coverage tolerance")),
      radius_ratio(schema.Value("radius_ratio", "", "mean triangle radius ratio (1 = equilateral)")),
      min_angle_deg(schema.Value("min_angle_deg", "deg", "mean smallest triangle angle")),
      skinny_fraction(schema.Value("skinny_fraction", "fraction", "triangles with a small minimum angle")),
      reconstruct(schema.Timing("reconstruct", "wall time of Reconstruct()")),
      stage(schema.TimingFamily("stage.", "stage.<name>", "the method's own stage times")) {
  for (const std::string& trace : TraceNames()) {
    trace_final.push_back(schema.Value(trace + "_final", "", "last value of the method's " + trace + " trace"));
    trace_at.push_back(schema.ValueFamily(trace + "@e", trace + "@e<epoch, 3 digits>", "",
                                          "the " + trace + " trace at a recorded epoch"));
  }
}

const SurfaceRows& Rows() {
  static const SurfaceRows kRows;
  return kRows;
}

std::string EpochKey(const std::string& trace, int epoch) {
  std::string digits = std::to_string(epoch);
  if (digits.size() < 3) digits.insert(0, 3 - digits.size(), '0');
  return trace + "@e" + digits;
}

namespace {

using reports::Direction;
using reports::ResultRow;

/// The per-(group, method) headline metrics, in the summary table's column order.
std::vector<kit::Headline> Headlines() {
  const SurfaceRows& f = Rows();
  return {{&f.trace_final[0], Direction::kLowerIsBetter}, {&f.eps_mm, Direction::kLowerIsBetter},
          {&f.eps_rel, Direction::kLowerIsBetter},        {&f.epochs, Direction::kLowerIsBetter},
          {&f.nodes, Direction::kHigherIsBetter},         {&f.edges, Direction::kHigherIsBetter},
          {&f.triangles, Direction::kHigherIsBetter},     {&f.points, Direction::kHigherIsBetter},
          {&f.accuracy_mm, Direction::kLowerIsBetter},    {&f.completeness_mm, Direction::kLowerIsBetter},
          {&f.chamfer_mm, Direction::kLowerIsBetter},     {&f.hausdorff_mm, Direction::kLowerIsBetter},
          {&f.coverage, Direction::kHigherIsBetter},      {&f.radius_ratio, Direction::kHigherIsBetter},
          {&f.min_angle_deg, Direction::kHigherIsBetter}, {&f.skinny_fraction, Direction::kLowerIsBetter}};
}

/// The summary of each trace recorded at epochs (p14 Fig. 3), in name order.
std::vector<kit::TraceSummarySpec> TraceSpecs(const SurfaceReportInput& in) {
  std::map<std::string, size_t> traces;  // name -> index in TraceNames()
  for (size_t t = 0; t < TraceNames().size(); ++t) traces[TraceNames()[t]] = t;
  std::vector<kit::TraceSummarySpec> specs;
  for (const auto& [trace, t] : traces) {
    kit::TraceSummarySpec spec{trace, "epoch", trace + " (method units; eps_g: metres)", {}, &Rows().category,
                               in.params->categories};
    for (int e : in.params->trace_epochs) spec.steps.emplace_back(e, Rows().trace_at[t].At(EpochKey(trace, e)));
    specs.push_back(std::move(spec));
  }
  return specs;
}

/// Traces recorded at epochs (p14 Fig. 3), in name order, per method and group.
void AddTraces(const kit::RowIndex& index, const SurfaceReportInput& in, kit::MetricSink* sink,
               reports::ExperimentReport* report) {
  for (const kit::TraceSummarySpec& spec : TraceSpecs(in)) {
    for (const auto& m : *in.row_methods) {
      for (const std::string& g : *in.groups) {
        const kit::RowRefs& rs = index.Ok(m.label, g);
        if (!rs.empty()) kit::AddTraceSummary(spec, rs, m.label, g, sink, report);
      }
    }
  }
}

void AddPictures(const std::vector<ResultRow>& rows, reports::ExperimentReport* report) {
  const SurfaceRows& f = Rows();
  for (const auto& r : rows) {
    if (f.picture.Get(r).empty()) continue;
    reports::ImageFigure img;
    img.id = "picture_" + kit::IdSlug(r.trial_id + "_" + r.method);
    img.title = r.trial_id + ", " + r.method;
    auto v = [&](const kit::ValueField& field) {
      const auto x = field.Get(r);
      return x ? reports::FormatForPeople(*x) : std::string("-");
    };
    img.caption = "nodes " + v(f.nodes) + ", edges " + v(f.edges) + ", triangles " + v(f.triangles) +
                  ", eps_g (method) " + v(f.trace_final[0]) + " m, eps (harness) " + v(f.eps_mm) + " mm" +
                  (f.chamfer_mm.Get(r) ? ", Chamfer to the true surface " + v(f.chamfer_mm) + " mm" : "") +
                  ". Spheres: vertices sized and coloured (viridis) by the per-vertex value (p14: mean APSP "
                  "length); dark lines: edges; light surface: triangles; grey dots: input points.";
    img.path = f.picture.Get(r);
    report->images.push_back(std::move(img));
  }
}

}  // namespace

std::vector<std::string> SurfaceMetricNames(const SurfaceReportInput& in) {
  const std::vector<std::string> methods = MethodLabels(*in.row_methods);
  std::vector<std::string> names = kit::MeansMetricNames(methods, *in.groups, Headlines());
  for (const std::string& m : methods) names.push_back("reconstruct_ms_mean/" + m);
  for (const kit::TraceSummarySpec& spec : TraceSpecs(in)) {
    for (const std::string& m : methods) {
      for (const std::string& g : *in.groups) {
        for (auto& name : kit::TraceSummaryMetricNames(spec, m, g)) names.push_back(std::move(name));
      }
    }
  }
  return names;
}

Status AggregateSurfaceRows(const std::vector<ResultRow>& rows, const SurfaceReportInput& in,
                            reports::ExperimentReport* report) {
  const SurfaceRows& f = Rows();
  const kit::RowIndex index(rows, &f.group);
  const std::vector<std::string> methods = MethodLabels(*in.row_methods);
  kit::MetricSink sink(report);
  report->tables.push_back(kit::MeansByMethodAndGroup("summary", "Means per method and group (ok rows)", index, methods,
                                                      *in.groups, Headlines(), f.reconstruct, &sink));
  // Run time over every ok row of the method (p14: "average response time about 115 ms").
  for (const std::string& m : methods) {
    sink.AddMeanTiming("reconstruct_ms_mean/" + m, kit::Collect(index.AllOk(m), f.reconstruct));
  }
  AddTraces(index, in, &sink, report);
  if (in.params->added_sigma_mm.size() > 1) {
    for (auto& c : kit::MeanCurvesOverGroups(
             index, methods,
             {&f.chamfer_mm, &f.hausdorff_mm, &f.accuracy_mm, &f.completeness_mm, &f.coverage, &f.triangles,
              &f.radius_ratio, &f.eps_mm},
             f.added_sigma_mm, "noise_", " vs added isotropic noise on top of the sensor model (mean over instances)",
             "added sigma (mm)")) {
      report->line_charts.push_back(std::move(c));
    }
  }
  AddPictures(rows, report);
  return Status::Ok();
}

}  // namespace perceptbench::experiments::p14
