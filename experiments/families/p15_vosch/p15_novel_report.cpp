// The report of family p15_novel_views (p15_novel_views.h): Table III with LSM's c chosen per cell on
// the test views (as the paper), with c fixed in advance, cell by cell against the paper's values
// (paper.published entries "Table III <condition name | total>, <descriptor> + <classifier>"), the
// paper's claims, per-entry metrics and confusion matrices.
#include <algorithm>
#include <cmath>
#include <limits>

#include "experiments/families/kit/metric_sink.h"
#include "experiments/families/kit/row_index.h"
#include "experiments/families/p15_vosch/p15_novel_views.h"

namespace perceptbench::experiments::p15 {

NovelRows::NovelRows()
    : common(&schema, ClassifiedOptions(/*classify=*/true)),
      entry(&schema),
      condition(schema.Label("condition", "the condition's name (paper Table III row)")) {}

const NovelRows& Rows() {
  static const NovelRows kRows;
  return kRows;
}

namespace {

using reports::ResultRow;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// "<descriptor>/<classifier>/<condition | total>": what a Table III cell's metrics end in.
std::string Table3Suffix(const std::string& d, const std::string& cl, const std::string& cond) {
  return d + "/" + cl + "/" + (cond.empty() ? std::string("total") : cond);
}

// The entries of one (descriptor, classifier) cell. LSM's c (Sec. VI-C3): "we tested all the choices
// with a break for ten (10, 20, ...) as the dimension of subspace c in LSM, and set the best one" --
// the selection uses the TEST data. Each cell (condition x classifier x descriptor, and the Total row
// on its own) reports the best entry of its group on that cell's views (ties: the entry listed
// first); the fixed entry (fixed_entries, or the group's only entry) is reported beside it.
struct Group {
  std::vector<std::string> entries;  // labels, in file order
  std::string fixed;                 // "" when no entry is marked fixed
};

class NovelReport {
 public:
  NovelReport(const std::vector<ResultRow>& rows, const NovelReportInput& in)
      : in_(in), rows_(rows), by_condition_(rows, &Rows().condition), all_(rows) {
    const NovelParams& p = *in_.params;
    for (const auto& m : p.methods) {
      Group& g = groups_[{m.descriptor, m.classifier}];
      g.entries.push_back(m.label);
      if (std::find(p.fixed_entries.begin(), p.fixed_entries.end(), m.label) != p.fixed_entries.end()) g.fixed = m.label;
    }
    for (auto& [key, g] : groups_) {
      if (g.fixed.empty() && g.entries.size() == 1) g.fixed = g.entries.front();
    }
  }

  void AddTable3(kit::MetricSink* sink, reports::ExperimentReport* report) const;
  void AddClaims(reports::ExperimentReport* report) const;
  Status AddEntries(kit::MetricSink* sink, reports::ExperimentReport* report) const;
  void AddSegmentation(kit::MetricSink* sink) const;

 private:
  struct Tables {
    reports::Table best, fixed, versus;
  };

  // The rows of `label` in condition `cond` ("" = every condition): ok and failed, not skipped.
  AccuracyCount Count(const std::string& label, const std::string& cond) const {
    const kit::RowIndex& index = cond.empty() ? all_ : by_condition_;
    return CountCorrect(index.Ok(label, cond), index.FailedRows(label, cond), Rows().common.correct);
  }
  double Acc(const std::string& label, const std::string& cond) const { return Count(label, cond).Pct(); }

  std::string BestEntry(const Group& g, const std::string& cond) const {
    std::string best;
    double best_acc = -1;
    for (const auto& label : g.entries) {
      const double a = Acc(label, cond);
      if (std::isfinite(a) && a > best_acc) best_acc = a, best = label;
    }
    return best;
  }

  // The paper's value of a cell: paper.published "Table III <condition | total>, <d> + <cl>".
  double Paper(const std::string& cond, const std::string& cl, const std::string& d) const {
    const std::string quantity = "Table III " + (cond.empty() ? std::string("total") : cond) + ", " + d + " + " + cl;
    for (const PublishedValue& v : in_.spec->published) {
      if (v.quantity == quantity) return v.value ? *v.value : kNaN;
    }
    return kNaN;
  }

  std::string Cell(const std::string& label, const std::string& cond) const {
    return label.empty() ? std::string("-") : Fixed(Acc(label, cond), 1);
  }

  void AddRotationClaims(const std::string& cond, reports::ExperimentReport* report) const;
  void AddCells(const std::string& cond, const std::string& cond_label, const std::string& cl, kit::MetricSink* sink,
                Tables* t) const;

  // The accuracy of the (d, cl) group's best or fixed entry in `cond`; NaN without one.
  double GroupAcc(const std::string& d, const std::string& cl, const std::string& cond, bool best) const {
    auto it = groups_.find({d, cl});
    if (it == groups_.end()) return kNaN;
    const std::string label = best ? BestEntry(it->second, cond) : it->second.fixed;
    return label.empty() ? kNaN : Acc(label, cond);
  }

  const NovelReportInput& in_;
  const std::vector<ResultRow>& rows_;
  const kit::RowIndex by_condition_, all_;
  std::map<std::pair<std::string, std::string>, Group> groups_;  // (descriptor, classifier) -> entries
};

// One line of table3 and table3_fixed_c (condition x classifier, a cell per descriptor), the matching
// table3_vs_paper lines and metrics "table3_pct/<d>/<cl>/<condition|total>" (best entry per cell) and
// "table3_fixed_pct/..." (fixed entry).
void NovelReport::AddCells(const std::string& cond, const std::string& cond_label, const std::string& cl,
                           kit::MetricSink* sink, Tables* t) const {
  std::vector<std::string> line = {cond_label, cl}, fixed_line = {cond_label, cl};
  for (const auto& d : Descriptors(in_.params->methods)) {
    auto it = groups_.find({d, cl});
    if (it == groups_.end()) {
      line.push_back("-");
      fixed_line.push_back("-");
      continue;
    }
    const std::string best = BestEntry(it->second, cond);
    const std::string& fixed = it->second.fixed;
    line.push_back(Cell(best, cond));
    fixed_line.push_back(Cell(fixed, cond));
    const double paper = Paper(cond, cl, d);
    const double ours_best = best.empty() ? kNaN : Acc(best, cond);
    const double ours_fixed = fixed.empty() ? kNaN : Acc(fixed, cond);
    const int n = best.empty() ? 0 : Count(best, cond).n;
    t->versus.rows.push_back({cond_label, cl, d, Fixed(paper, 1), Fixed(ours_best, 1), best.empty() ? "-" : best,
                              Fixed(ours_best - paper, 1), Fixed(ours_fixed, 1), fixed.empty() ? "-" : fixed,
                              Fixed(ours_fixed - paper, 1), std::to_string(n)});
    const std::string suffix = Table3Suffix(d, cl, cond);
    if (std::isfinite(ours_best)) sink->Add("table3_pct/" + suffix, ours_best, reports::Direction::kHigherIsBetter);
    if (std::isfinite(ours_fixed)) {
      sink->Add("table3_fixed_pct/" + suffix, ours_fixed, reports::Direction::kHigherIsBetter);
    }
  }
  t->best.rows.push_back(line);
  t->fixed.rows.push_back(fixed_line);
}

void NovelReport::AddTable3(kit::MetricSink* sink, reports::ExperimentReport* report) const {
  Tables t{{"table3",
            "Table III: accuracy (%) on novel views, LSM's c chosen per cell on the test views (as the "
            "paper; see table3_fixed_c for one c per descriptor fixed in advance)",
            {"condition", "classifier"},
            {}},
           {"table3_fixed_c",
            "Table III with one entry per descriptor fixed in advance (fixed_entries: LSM c as Table II), "
            "no selection on the test data",
            {"condition", "classifier"},
            {}},
           {"table3_vs_paper",
            "Table III cell by cell: the paper's value, ours with c chosen on the test views (the "
            "paper's protocol), ours with the fixed c, and the differences (ours - paper)",
            {"condition", "classifier", "descriptor", "paper %", "ours best-c %", "best entry", "diff best-c",
             "ours fixed-c %", "fixed entry", "diff fixed-c", "views"},
            {}}};
  for (const auto& d : Descriptors(in_.params->methods)) t.best.columns.push_back(d), t.fixed.columns.push_back(d);
  std::vector<std::pair<std::string, std::string>> row_keys;  // (condition name, its label); "" = Total
  for (const auto& c : in_.params->conditions) row_keys.push_back({c.name, c.label});
  row_keys.push_back({"", "Total"});
  for (const auto& [cond, cond_label] : row_keys) {
    for (const auto& cl : Classifiers(in_.params->methods)) AddCells(cond, cond_label, cl, sink, &t);
  }
  report->tables.push_back(std::move(t.best));
  report->tables.push_back(std::move(t.fixed));
  report->tables.push_back(std::move(t.versus));
}

// The paper's claims: VOSCH holds under arbitrary rotation (e) where the rotation-variant C3-HLAC and
// ConVOSCH collapse (paper LSM: 100% vs 16.7%); VOSCH has the best total. Checked per classifier,
// with the best-c selection and with the fixed c.
void NovelReport::AddClaims(reports::ExperimentReport* report) const {
  reports::Table claims{"table3_claims", "Table III claims (accuracy %)",
                        {"claim", "classifier", "selection", "VOSCH", "C3-HLAC", "ConVOSCH", "GRSD2", "verdict"},
                        {}};
  std::string rotation_condition;  // the first condition with arbitrary rotations
  for (const auto& c : in_.params->conditions) {
    if (!c.upright && rotation_condition.empty()) rotation_condition = c.name;
  }
  for (const auto& cl : Classifiers(in_.params->methods)) {
    for (bool best : {true, false}) {
      for (int claim = 0; claim < 2; ++claim) {
        if (claim == 0 && rotation_condition.empty()) continue;
        const std::string cond = claim == 0 ? rotation_condition : "";
        const double v = GroupAcc("VOSCH", cl, cond, best), c3 = GroupAcc("C3-HLAC", cl, cond, best),
                     con = GroupAcc("ConVOSCH", cl, cond, best), g = GroupAcc("GRSD2", cl, cond, best);
        if (!std::isfinite(v)) continue;
        bool holds = true;
        for (double other : {c3, con, g}) holds = holds && (!std::isfinite(other) || v > other);
        claims.rows.push_back({claim == 0 ? "(e) arbitrary rotation: VOSCH above C3-HLAC and ConVOSCH (and GRSD2)"
                                          : "Total: VOSCH best of the four descriptors",
                               cl, best ? "best c per cell (test data)" : "fixed c", Fixed(v, 1), Fixed(c3, 1),
                               Fixed(con, 1), Fixed(g, 1), holds ? "holds" : "refuted"});
      }
    }
  }
  report->tables.push_back(std::move(claims));
  if (!rotation_condition.empty()) AddRotationClaims(rotation_condition, report);
}

// The (e) claim with the kit's verdict (report claims), on the entries fixed in advance (a c chosen on
// the test views would bias the comparison): VOSCH's accuracy above each rotation-variant descriptor's.
void NovelReport::AddRotationClaims(const std::string& cond, reports::ExperimentReport* report) const {
  for (const auto& cl : Classifiers(in_.params->methods)) {
    auto vosch = groups_.find({"VOSCH", cl});
    if (vosch == groups_.end() || vosch->second.fixed.empty()) continue;
    for (const std::string other : {"C3-HLAC", "ConVOSCH"}) {
      auto it = groups_.find({other, cl});
      if (it == groups_.end() || it->second.fixed.empty()) continue;
      report->claims.push_back(ClaimHigherAccuracy(
          "table3_" + IdPart(cond) + "_vosch_above_" + IdPart(other) + "_" + IdPart(cl),
          "Table III (e), Sec. VI-C3: under arbitrary rotations VOSCH (rotation invariant) is more accurate than the "
          "rotation-variant " + other + " (" + cl + ", entries fixed in advance)",
          vosch->second.fixed, Count(vosch->second.fixed, cond), it->second.fixed, Count(it->second.fixed, cond)));
    }
  }
}

// Every entry's accuracy per condition and in total, and its confusion matrix over all conditions.
Status NovelReport::AddEntries(kit::MetricSink* sink, reports::ExperimentReport* report) const {
  std::vector<std::string> labels;
  for (const auto& o : *in_.objects) labels.push_back(o.id);
  for (const auto& m : in_.params->methods) {
    for (const auto& c : in_.params->conditions) {
      const double a = Acc(m.label, c.name);
      if (std::isfinite(a)) sink->Add("accuracy_pct/" + m.label + "/" + c.name, a, reports::Direction::kHigherIsBetter);
    }
    const double total = Acc(m.label, "");
    if (std::isfinite(total)) sink->Add("accuracy_pct/" + m.label + "/total", total, reports::Direction::kHigherIsBetter);
    PB_ASSIGN_OR_RETURN(reports::ConfusionMatrixFigure fig,
                        ConfusionOf("confusion_" + m.label,
                                    "Confusion matrix, " + m.label + " (all conditions; rows: truth)", labels, rows_,
                                    m.label, Rows().common));
    report->confusion_matrices.push_back(std::move(fig));
  }
  return Status::Ok();
}

// The share of tested objects (not skipped) that got a cluster of their own.
void NovelReport::AddSegmentation(kit::MetricSink* sink) const {
  const std::string& first = in_.params->methods.front().label;
  const kit::RowRefs tested = Concat(all_.Ok(first), all_.FailedRows(first));
  int segmented = 0;
  for (const ResultRow* r : tested) segmented += Rows().common.points.Get(*r).has_value();
  if (!tested.empty()) {
    sink->Add("segmented_pct", 100.0 * segmented / tested.size(), reports::Direction::kHigherIsBetter);
  }
}

}  // namespace

std::vector<std::string> NovelMetricNames(const NovelParams& params) {
  std::vector<std::string> conditions;
  for (const auto& c : params.conditions) conditions.push_back(c.name);
  std::vector<std::string> names = {"segmented_pct"};
  for (const auto& m : params.methods) {
    for (const auto& c : conditions) names.push_back("accuracy_pct/" + m.label + "/" + c);
    names.push_back("accuracy_pct/" + m.label + "/total");
  }
  conditions.push_back("");  // total
  for (const auto& cond : conditions) {
    for (const auto& cl : Classifiers(params.methods)) {
      for (const auto& d : Descriptors(params.methods)) {
        names.push_back("table3_pct/" + Table3Suffix(d, cl, cond));
        names.push_back("table3_fixed_pct/" + Table3Suffix(d, cl, cond));
      }
    }
  }
  return names;
}

Status AggregateNovelViews(const std::vector<ResultRow>& rows, const NovelReportInput& in,
                           reports::ExperimentReport* report) {
  const NovelReport r(rows, in);
  kit::MetricSink sink(report);
  r.AddTable3(&sink, report);
  r.AddClaims(report);
  PB_RETURN_IF_ERROR(r.AddEntries(&sink, report));
  r.AddSegmentation(&sink);
  if (!in.notes->empty()) {
    reports::Table n{"database_notes", "Database notes", {"note"}, {}};
    for (const auto& note : *in.notes) n.rows.push_back({note});
    report->tables.push_back(std::move(n));
  }
  return Status::Ok();
}

}  // namespace perceptbench::experiments::p15
