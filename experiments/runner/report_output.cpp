#include "experiments/runner/report_output.h"

#include <filesystem>
#include <set>

#include "experiments/evaluators/timing_stats.h"
#include "experiments/runner/provenance.h"
#include "reports/report_writer.h"

namespace perceptbench::experiments {

Result<reports::ExperimentReport> BuildReport(const ExperimentSpec& spec, const PlannedExperiment& plan,
                                              const std::vector<reports::ResultRow>& rows, const RunContext& context) {
  reports::ExperimentReport report;
  report.id = spec.id;
  report.title = spec.title;
  report.citation = spec.citation;
  report.source = spec.source;
  report.task_family = spec.task;
  report.stand_in_note = spec.stand_in_note;
  report.rows = rows;
  PB_RETURN_IF_ERROR(plan.Aggregate(rows, &report).WithContext(spec.file));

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
  for (const auto& p : spec.published) {
    reports::Comparison c;
    c.quantity = p.quantity;
    c.published = p.value;
    c.unit = p.unit;
    c.note = p.note;
    for (const auto& m : report.metrics) {
      if (m.name == p.metric) c.ours = m.value;
    }
    if (!p.metric.empty() && !names.count(p.metric)) {
      return InvalidInput(spec.file + ": paper.published: '" + p.quantity + "' names metric '" + p.metric +
                          "' that this experiment does not report");
    }
    report.comparisons.push_back(std::move(c));
  }

  nlohmann::json provenance = CollectProvenance();
  provenance["run"] = {{"experiment_file", spec.file},
                       {"config_hash", spec.config_hash},
                       {"seed", spec.seed},
                       {"quick", spec.quick},
                       {"repeats", spec.repeats},
                       {"threads", context.threads},
                       {"command_line", context.command_line},
                       {"started_utc", context.started_utc},
                       {"finished_utc", context.finished_utc},
                       {"merged_shards", context.merged_shards},
                       {"render_cache", {{"dir", context.cache_dir}, {"hits", context.cache_hits}, {"misses", context.cache_misses}}},
                       {"peak_memory_mib", evaluators::PeakMemoryMiB()}};
  provenance["renderer"] = context.renderer;
  report.provenance = std::move(provenance);
  return report;
}

Status WriteExperimentOutputs(const ExperimentSpec& spec, const PlannedExperiment& plan,
                              const std::vector<reports::ResultRow>& rows, const RunContext& context,
                              const std::string& dir) {
  PB_ASSIGN_OR_RETURN(reports::ExperimentReport report, BuildReport(spec, plan, rows, context));
  return reports::WriteExperimentReport(dir, report).status();
}

}  // namespace perceptbench::experiments
