#include "experiments/runner/report_output.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "experiments/evaluators/timing_stats.h"
#include "experiments/families/kit/claims.h"
#include "experiments/families/kit/head_to_head.h"
#include "experiments/families/kit/row_schema.h"
#include "experiments/runner/artifact_store.h"
#include "experiments/runner/data_provenance.h"
#include "experiments/runner/provenance.h"
#include "reports/report_writer.h"

namespace perceptbench::experiments {
namespace {

/// paper.claims: each claim's verdict from our metrics (kit::ClaimHigherProportion). A claim naming
/// a metric the experiment does not report is an error at its entry, unless rows failed (the metric
/// may be missing for lack of rows: the claim is then reported inconclusive).
Status AddPaperClaims(const ExperimentSpec& spec, reports::ExperimentReport* report) {
  std::map<std::string, double> metrics;
  for (const auto& m : report->metrics) metrics[m.name] = m.value;
  const bool failed_rows = reports::CountRows(*report).failed > 0;
  for (const PaperClaim& claim : spec.claims) {
    kit::Proportion sides[2];
    std::string missing;
    for (int i = 0; i < 2; ++i) {
      const ClaimSide& side = i == 0 ? claim.higher : claim.than;
      sides[i].name = side.name;
      for (const std::string* name : {&side.successes_metric, &side.n_metric}) {
        if (!metrics.count(*name)) missing = *name;
      }
      if (!missing.empty()) continue;
      sides[i].successes = int(std::lround(metrics.at(side.successes_metric)));
      sides[i].n = int(std::lround(metrics.at(side.n_metric)));
    }
    if (!missing.empty() && !failed_rows) {
      return claim.node.Error("paper.claims: metric '" + missing + "' is not reported by this experiment");
    }
    reports::Claim c = kit::ClaimHigherProportion(claim.id, claim.statement, sides[0], sides[1]);
    if (!missing.empty()) {
      c.verdict = reports::ClaimVerdict::kInconclusive;
      c.evidence = "metric '" + missing + "' missing (failed rows)";
      c.deciding_value.reset();
      c.interval_low.reset();
      c.interval_high.reset();
    }
    report->claims.push_back(std::move(c));
  }
  return Status::Ok();
}

/// Our 95 % interval of a compared rate, where the family reports one beside it by name: metric
/// "<stem>_pct/<rest>" or "<stem>_rate/<rest>" pairs with the rates "<stem>_ci95_low/<rest>" and
/// "<stem>_ci95_high/<rest>" (in [0, 1]; x 100 for a _pct metric), as p01's recognition_pct/cvfh_n5
/// with recognition_ci95_low/cvfh_n5 (experiments/families/p01_cvfh). Other metrics have none.
void SetOursInterval(const std::map<std::string, double>& metrics, reports::Comparison* c) {
  if (c->metric.empty()) return;
  const size_t slash = c->metric.find('/');
  std::string stem = c->metric.substr(0, slash);
  const std::string rest = slash == std::string::npos ? "" : c->metric.substr(slash);
  double scale = 1.0;
  auto strip = [&stem](const std::string& suffix) {
    const bool has =
        stem.size() > suffix.size() && stem.compare(stem.size() - suffix.size(), suffix.size(), suffix) == 0;
    if (has) stem.resize(stem.size() - suffix.size());
    return has;
  };
  if (strip("_pct")) {
    scale = 100.0;
  } else if (!strip("_rate")) {
    return;
  }
  auto low = metrics.find(stem + "_ci95_low" + rest), high = metrics.find(stem + "_ci95_high" + rest);
  if (low == metrics.end() || high == metrics.end()) return;
  c->ours_low = scale * low->second;
  c->ours_high = scale * high->second;
}

/// paper.published: each published value next to our metric it names, with its interval and why. A
/// metric the experiment does not report is an error.
Status AddComparisons(const ExperimentSpec& spec, reports::ExperimentReport* report) {
  std::map<std::string, double> metric_values;
  for (const auto& m : report->metrics) metric_values[m.name] = m.value;
  for (const auto& p : spec.published) {
    reports::Comparison c;
    c.quantity = p.quantity;
    c.published = p.value;
    c.unit = p.unit;
    c.note = p.note;
    c.metric = p.metric;
    if (auto it = metric_values.find(p.metric); it != metric_values.end()) c.ours = it->second;
    SetOursInterval(metric_values, &c);
    if (p.why) {
      c.why_kind = p.why->kind;
      c.why = p.why->text;
    }
    if (!p.metric.empty() && !metric_values.count(p.metric)) {
      return InvalidInput(spec.file + ": paper.published: '" + p.quantity + "' names metric '" + p.metric +
                          "' that this experiment does not report");
    }
    report->comparisons.push_back(std::move(c));
  }
  return Status::Ok();
}

}  // namespace

Result<reports::ExperimentReport> BuildReport(const ExperimentSpec& spec, const PlannedExperiment& plan,
                                              const std::vector<reports::ResultRow>& rows, const RunContext& context) {
  reports::ExperimentReport report;
  report.id = spec.id;
  report.title = spec.title;
  report.citation = spec.citation;
  report.source = spec.source;
  report.task_family = spec.task;
  report.suite = ToString(spec.suite);
  report.stand_in_note = spec.stand_in_note;
  report.rows = rows;
  if (const kit::RowSchema* schema = plan.RowFields()) {
    for (const kit::FieldSpec& f : schema->fields()) {
      if (f.artifact) report.artifact_columns.push_back(f.name);
    }
  }
  PB_RETURN_IF_ERROR(plan.Aggregate(rows, &report).WithContext(spec.file));
  if (spec.head_to_head) {
    PB_ASSIGN_OR_RETURN(reports::HeadToHead h, kit::BuildHeadToHead(*spec.head_to_head, rows, plan.RowFields()));
    for (reports::Table& t : kit::HeadToHeadTables(h)) report.tables.push_back(std::move(t));
    report.head_to_head = std::move(h);
  }

  std::set<std::string> names;
  for (auto& m : report.metrics) {
    names.insert(m.name);
    if (auto it = spec.tolerances.find(m.name); it != spec.tolerances.end()) m.tolerance = it->second;
  }
  for (const auto& [metric, tolerance] : spec.tolerances) {
    if (!names.count(metric)) {
      return spec.root.Child("tolerances").value().Child(metric).value().Error(
          "tolerance for a metric this experiment does not report");
    }
  }
  PB_RETURN_IF_ERROR(AddComparisons(spec, &report));

  for (const auto& curve : spec.published_curves) {
    reports::LineChartFigure* figure = nullptr;
    std::string ids;
    for (auto& f : report.line_charts) {
      if (f.id == curve.figure) figure = &f;
      ids += (ids.empty() ? "" : ", ") + f.id;
    }
    if (!figure && reports::CountRows(report).failed > 0) continue;  // the figure may be missing for lack of rows
    if (!figure) {
      return curve.node.Error("paper.curves: figure '" + curve.figure + "' is not a figure of this experiment (" +
                              (ids.empty() ? std::string("it draws no line charts") : "its line charts: " + ids) + ")");
    }
    figure->published.push_back({curve.name, curve.x, curve.y});
  }

  PB_RETURN_IF_ERROR(AddPaperClaims(spec, &report));

  nlohmann::json provenance = CollectProvenance(context.git);
  provenance["run"] = {{"experiment_file", spec.file},
                       {"config_hash", spec.config_hash},
                       {"seed", spec.seed},
                       {"quick", spec.size == RunSize::kQuick},
                       {"size", ToString(spec.size)},
                       {"repeats", spec.repeats},
                       {"threads", context.threads},
                       {"command_line", context.command_line},
                       {"started_utc", context.started_utc},
                       {"finished_utc", context.finished_utc},
                       {"merged_shards", context.merged_shards},
                       {"render_cache", {{"dir", context.cache_dir}, {"hits", context.cache_hits}, {"misses", context.cache_misses}}},
                       {"peak_memory_mib", evaluators::PeakMemoryMiB()}};
  provenance["renderer"] = context.renderer;
  provenance["data"] = CollectDataProvenance();
  // What the family's Aggregate put there (e.g. "warnings" about its data) is kept; on a clash the
  // runner's key wins.
  for (const auto& item : report.provenance->items()) {
    if (!provenance.contains(item.key())) provenance[item.key()] = item.value();
  }
  report.provenance = std::move(provenance);
  return report;
}

Status WriteExperimentOutputs(const ExperimentSpec& spec, const PlannedExperiment& plan,
                              const std::vector<reports::ResultRow>& rows, const RunContext& context,
                              const std::string& dir) {
  PB_ASSIGN_OR_RETURN(reports::ExperimentReport report, BuildReport(spec, plan, rows, context));
  // The trials' logs of library console output (WorkerContext::EndTrial), for report.html to link.
  for (const std::string& id : plan.TrialIds()) {
    const std::string log = ArtifactStore::RelativeFolder(id) + "/log.txt";
    std::error_code ec;
    if (std::filesystem::is_regular_file(std::filesystem::path(dir) / log, ec)) report.trial_logs.push_back({id, log});
  }
  return reports::WriteExperimentReport(dir, report).status();
}

}  // namespace perceptbench::experiments
