#include "experiments/protocols/protocol_plan.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "experiments/evaluators/timing_stats.h"
#include "experiments/families/kit/row_schema.h"
#include "reports/text_format.h"

namespace perceptbench::experiments {
namespace {

using reports::FormatFixedC;
using reports::ResultRow;

// "1.5" -> "1_5", so a value can be part of a table/figure id (file stems are snake_case).
std::string IdSafe(const std::string& s) {
  std::string out;
  for (char c : s) out += (std::isalnum(static_cast<unsigned char>(c)) ? static_cast<char>(std::tolower(c)) : '_');
  return out;
}

class ProtocolPlan final : public PlannedExperiment {
 public:
  ProtocolPlan(ExperimentSpec spec, ProtocolSpec protocol, std::vector<ProtocolVariant> variants,
               std::vector<std::unique_ptr<PlannedExperiment>> children)
      : spec_(std::move(spec)), protocol_(std::move(protocol)), variants_(std::move(variants)), children_(std::move(children)) {
    for (size_t c = 0; c < children_.size(); ++c) {
      const auto& ids = children_[c]->TrialIds();
      for (size_t t = 0; t < ids.size(); ++t) {
        ids_.push_back(variants_[c].id_prefix + ids[t]);
        owner_.push_back({c, t});
      }
    }
    if (const kit::RowSchema* child = children_.front()->RowFields()) {
      schema_.Include(*child);
      if (protocol_.sweep) schema_.Label("sweep." + protocol_.sweep->name, "the protocol's sweep value, as written");
      if (protocol_.folds > 0) schema_.Label("fold", "the held-out fold (0-based)");
      has_schema_ = true;
    }
  }

  const std::vector<std::string>& TrialIds() const override { return ids_; }

  std::vector<ResultRow> RunTrial(size_t index, WorkerContext& context) const override {
    const auto [c, t] = owner_[index];
    std::vector<ResultRow> rows = children_[c]->RunTrial(t, context);
    for (auto& row : rows) {
      row.trial_id = ids_[index];
      if (protocol_.sweep) row.labels["sweep." + protocol_.sweep->name] = protocol_.sweep->values[variants_[c].sweep_index];
      if (protocol_.folds > 0) row.labels["fold"] = std::to_string(variants_[c].fold);
    }
    return rows;
  }

  const kit::RowSchema* RowFields() const override { return has_schema_ ? &schema_ : nullptr; }

  Status Aggregate(const std::vector<ResultRow>& rows, reports::ExperimentReport* report) const override {
    // Rows arrive in plan order, so each child's rows are one contiguous run; split them by trial id.
    std::map<std::string, size_t> child_of;
    for (size_t i = 0; i < ids_.size(); ++i) child_of[ids_[i]] = owner_[i].first;
    std::vector<std::vector<ResultRow>> per_child(children_.size());
    for (const auto& row : rows) {
      auto it = child_of.find(row.trial_id);
      if (it == child_of.end()) return InternalError("row of unknown trial '" + row.trial_id + "'");
      per_child[it->second].push_back(row);
    }
    const int folds = protocol_.folds > 0 ? protocol_.folds : 1;
    const size_t groups = children_.size() / folds;
    for (size_t g = 0; g < groups; ++g) {
      reports::ExperimentReport part;
      PB_RETURN_IF_ERROR(AggregateGroup(g, folds, per_child, &part));
      if (!protocol_.sweep) {
        MoveParts(std::move(part), "", "", report);
      } else {
        const std::string& value = protocol_.sweep->values[g];
        for (auto& m : part.metrics) m.name += "@" + protocol_.sweep->name + "=" + value;
        MoveParts(std::move(part), "_" + IdSafe(protocol_.sweep->name) + "_" + IdSafe(value),
                  " (" + protocol_.sweep->name + " = " + value + ")", report);
      }
    }
    if (!protocol_.sweep) return Status::Ok();
    const bool failed = std::any_of(rows.begin(), rows.end(), [](const ResultRow& r) {
      return r.status == reports::RowStatus::kFailed;
    });
    return AddSweepSummary(failed, report);
  }

 private:
  // The rows of one sweep value (all its folds) through the family's own aggregation, pooled; plus a
  // per-fold table of every non-timing metric.
  Status AggregateGroup(size_t g, int folds, const std::vector<std::vector<ResultRow>>& per_child,
                        reports::ExperimentReport* part) const {
    std::vector<ResultRow> pooled;
    for (int f = 0; f < folds; ++f) {
      const auto& r = per_child[g * folds + f];
      pooled.insert(pooled.end(), r.begin(), r.end());
    }
    PB_RETURN_IF_ERROR(children_[g * folds]->Aggregate(pooled, part));
    if (folds == 1) return Status::Ok();
    std::map<std::string, std::vector<double>> per_fold;  // metric -> value per fold
    for (int f = 0; f < folds; ++f) {
      reports::ExperimentReport one;
      PB_RETURN_IF_ERROR(children_[g * folds + f]->Aggregate(per_child[g * folds + f], &one));
      for (const auto& m : one.metrics) {
        if (!m.is_timing) per_fold[m.name].resize(folds, std::nan("")), per_fold[m.name][f] = m.value;
      }
    }
    reports::Table table{"folds", "Per-fold values (each fold held out once); the headline metrics pool all folds", {"metric"}, {}};
    for (int f = 0; f < folds; ++f) table.columns.push_back("fold " + std::to_string(f));
    table.columns.push_back("mean");
    table.columns.push_back("sd");
    for (const auto& [name, values] : per_fold) {
      std::vector<std::string> row{name};
      std::vector<double> finite;
      for (double v : values) {
        row.push_back(std::isnan(v) ? "" : FormatFixedC(v, 4));
        if (!std::isnan(v)) finite.push_back(v);
      }
      row.push_back(finite.empty() ? "" : FormatFixedC(evaluators::Mean(finite), 4));
      row.push_back(finite.size() < 2 ? "" : FormatFixedC(evaluators::SampleStddev(finite), 4));
      table.rows.push_back(std::move(row));
      reports::Metric sd;
      sd.name = name + "/fold_sd";
      sd.value = finite.size() < 2 ? 0.0 : evaluators::SampleStddev(finite);
      sd.direction = reports::Direction::kLowerIsBetter;
      part->metrics.push_back(sd);
    }
    part->tables.push_back(std::move(table));
    return Status::Ok();
  }

  static void MoveParts(reports::ExperimentReport&& part, const std::string& id_suffix, const std::string& title_suffix,
                        reports::ExperimentReport* report) {
    for (auto& m : part.metrics) report->metrics.push_back(std::move(m));
    for (auto& c : part.comparisons) report->comparisons.push_back(std::move(c));
    for (auto& t : part.tables) {
      t.id += id_suffix;
      t.title += title_suffix;
      report->tables.push_back(std::move(t));
    }
    for (auto& f : part.confusion_matrices) {
      f.id += id_suffix;
      f.title += title_suffix;
      report->confusion_matrices.push_back(std::move(f));
    }
    for (auto& f : part.line_charts) {
      f.id += id_suffix;
      f.title += title_suffix;
      report->line_charts.push_back(std::move(f));
    }
    for (auto& f : part.bar_charts) {
      f.id += id_suffix;
      f.title += title_suffix;
      report->bar_charts.push_back(std::move(f));
    }
    for (auto& f : part.images) {
      f.id += id_suffix;
      f.title += title_suffix;
      report->images.push_back(std::move(f));
    }
  }

  // The group of a metric: its name before the first '/' ("accuracy" of "accuracy/pcl_vfh_nn").
  static std::string Group(const std::string& base) { return base.substr(0, base.find('/')); }
  // Whether the sweep's table and charts show `base` (protocol.sweep.metrics; empty = every metric).
  bool Shown(const std::string& base) const {
    const auto& shown = protocol_.sweep->metrics;
    return shown.empty() || std::find(shown.begin(), shown.end(), Group(base)) != shown.end();
  }

  // One table (value x metric) and, for numeric values, one line chart per metric group ("accuracy",
  // "classify_ms", ...), one series per metric of the group ("accuracy/pcl_vfh_nn"); only the groups
  // protocol.sweep.metrics names when it names any (an unknown one is an error, unless rows failed).
  Status AddSweepSummary(bool failed_rows, reports::ExperimentReport* report) const {
    const SweepSpec& sweep = *protocol_.sweep;
    std::map<std::string, std::map<size_t, double>> by_base;  // "accuracy/m" -> value index -> metric
    std::set<std::string> groups;
    for (const auto& m : report->metrics) {
      for (size_t i = 0; i < sweep.values.size(); ++i) {
        const std::string suffix = "@" + sweep.name + "=" + sweep.values[i];
        if (m.name.size() > suffix.size() && m.name.compare(m.name.size() - suffix.size(), suffix.size(), suffix) == 0) {
          const std::string base = m.name.substr(0, m.name.size() - suffix.size());
          groups.insert(Group(base));
          if (Shown(base)) by_base[base][i] = m.value;
        }
      }
    }
    for (const std::string& g : sweep.metrics) {
      if (groups.count(g) || failed_rows) continue;
      return spec_.root.Child("protocol").value().Child("sweep").value().Child("metrics").value().Error(
          "metric group '" + g + "' is not reported by this experiment");
    }
    reports::Table table{"sweep_" + IdSafe(sweep.name), "Metrics vs " + sweep.label, {sweep.name}, {}};
    for (const auto& [base, values] : by_base) table.columns.push_back(base);
    for (size_t i = 0; i < sweep.values.size(); ++i) {
      std::vector<std::string> row{sweep.values[i]};
      for (const auto& [base, values] : by_base) {
        auto it = values.find(i);
        row.push_back(it == values.end() ? "" : FormatFixedC(it->second, 6));
      }
      table.rows.push_back(std::move(row));
    }
    report->tables.push_back(std::move(table));
    if (!sweep.numeric) return Status::Ok();

    std::map<std::string, reports::LineChartFigure> charts;  // group -> chart
    auto chart_for = [&](const std::string& base) -> reports::LineChartFigure& {
      const std::string group = base.substr(0, base.find('/'));
      auto& chart = charts[group];
      if (chart.id.empty()) {
        chart.id = "sweep_" + IdSafe(group) + "_vs_" + IdSafe(sweep.name);
        chart.title = group + " vs " + sweep.label;
        chart.x_label = sweep.label;
        chart.y_label = group;
      }
      return chart;
    };
    for (const auto& [base, values] : by_base) {
      const std::string sd_suffix = "/fold_sd";  // spread across folds: in the table, not the curves
      if (base.size() > sd_suffix.size() && base.compare(base.size() - sd_suffix.size(), sd_suffix.size(), sd_suffix) == 0) continue;
      reports::LineSeries series;
      series.name = base;
      for (const auto& [i, y] : values) {
        series.x.push_back(sweep.numbers[i]);
        series.y.push_back(y);
      }
      chart_for(base).series.push_back(std::move(series));
    }
    // The paper's points for the same metrics, where paper.published names "<base>@<name>=<value>".
    std::map<std::string, reports::LineSeries> published;
    for (const auto& p : spec_.published) {
      if (!p.value) continue;
      for (size_t i = 0; i < sweep.values.size(); ++i) {
        const std::string suffix = "@" + sweep.name + "=" + sweep.values[i];
        if (p.metric.size() > suffix.size() && p.metric.compare(p.metric.size() - suffix.size(), suffix.size(), suffix) == 0) {
          const std::string base = p.metric.substr(0, p.metric.size() - suffix.size());
          if (!Shown(base)) continue;
          auto& s = published[base];
          s.name = "paper: " + base;
          s.x.push_back(sweep.numbers[i]);
          s.y.push_back(*p.value);
        }
      }
    }
    for (auto& [base, series] : published) chart_for(base).published.push_back(std::move(series));
    for (auto& [group, chart] : charts) report->line_charts.push_back(std::move(chart));
    return Status::Ok();
  }

  ExperimentSpec spec_;
  ProtocolSpec protocol_;
  std::vector<ProtocolVariant> variants_;
  std::vector<std::unique_ptr<PlannedExperiment>> children_;
  std::vector<std::string> ids_;
  std::vector<std::pair<size_t, size_t>> owner_;  // trial index -> (child, child trial index)
  kit::RowSchema schema_;  // the children's row fields + the protocol's labels, when they declare any
  bool has_schema_ = false;
};

}  // namespace

Result<std::unique_ptr<PlannedExperiment>> PlanWithProtocol(const ExperimentSpec& spec, const ProtocolSpec& protocol,
                                                            const FamilyFactory& factory,
                                                            const FamilyContext& context) {
  PB_ASSIGN_OR_RETURN(std::vector<ProtocolVariant> variants, ExpandProtocol(spec, protocol));
  std::vector<std::unique_ptr<PlannedExperiment>> children;
  for (auto& v : variants) {
    auto planned = factory(v.spec, context);
    if (!planned.ok()) return planned.status().WithContext("protocol variant '" + v.id_prefix.substr(0, v.id_prefix.size() - 1) + "'");
    Status keys = v.spec.root.CheckAllKeysUsed();
    if (!keys.ok()) {
      const std::string& m = keys.message();
      if (v.fold >= 0 && (m.find("protocol.fold:") != std::string::npos || m.find(": protocol: unknown key") != std::string::npos)) {
        return spec.root.Child("protocol").value().Child("folds").value().Error(
            "task family '" + spec.task + "' does not support protocol.folds");
      }
      return keys.WithContext("protocol variant '" + v.id_prefix.substr(0, v.id_prefix.size() - 1) + "'");
    }
    children.push_back(std::move(planned).value());
  }
  spec.root.AcceptSubtree();  // every key was checked in the variants
  return std::unique_ptr<PlannedExperiment>(
      new ProtocolPlan(spec, protocol, std::move(variants), std::move(children)));
}

}  // namespace perceptbench::experiments
