#include "experiments/families/kit/head_to_head.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <string>

#include "experiments/evaluators/paired_tests.h"
#include "experiments/evaluators/proportion_intervals.h"
#include "reports/text_format.h"

namespace perceptbench::experiments::kit {
namespace {

using reports::HeadToHead;
using reports::ResultRow;
using reports::RowStatus;

const FieldSpec* FindField(const RowSchema& schema, const std::string& name, FieldKind kind) {
  for (const FieldSpec& f : schema.fields()) {
    if (!f.keyed && f.kind == kind && f.name == name) return &f;
  }
  return nullptr;
}

std::string DeclaredNames(const RowSchema& schema, FieldKind kind) {
  std::string out;
  for (const FieldSpec& f : schema.fields()) {
    if (!f.keyed && f.kind == kind) out += (out.empty() ? "" : ", ") + f.name;
  }
  return out.empty() ? "none" : out;
}

// One paired trial: each method's row, in HeadToHead::methods order.
struct PairedTrial {
  std::vector<const ResultRow*> rows;
};

double CorrectOf(const ResultRow& row, const std::string& field) {
  if (row.status != RowStatus::kOk) return 0.0;
  auto it = row.values.find(field);
  return it != row.values.end() && it->second >= 0.5 ? 1.0 : 0.0;
}

std::optional<double> ErrorOf(const ResultRow& row, const std::string& field) {
  if (row.status != RowStatus::kOk) return std::nullopt;
  auto it = row.values.find(field);
  if (it == row.values.end() || !std::isfinite(it->second)) return std::nullopt;
  return it->second;
}

// The methods compared: the listed ones (each must have rows) or every method of the rows.
Result<std::vector<std::string>> ComparedMethods(const HeadToHeadSpec& spec, const std::vector<ResultRow>& rows) {
  std::vector<std::string> present;
  for (const ResultRow& r : rows) {
    if (std::find(present.begin(), present.end(), r.method) == present.end()) present.push_back(r.method);
  }
  std::string listed;
  for (const std::string& m : present) listed += (listed.empty() ? "" : ", ") + m;
  if (spec.methods.empty()) {
    if (present.size() < 2) return spec.node.Error("head_to_head needs two methods; the rows have: " + listed);
    return present;
  }
  for (const std::string& m : spec.methods) {
    if (std::find(present.begin(), present.end(), m) == present.end()) {
      return spec.node.Child("methods").value().Error("no rows for method '" + m + "' (the rows have: " + listed + ")");
    }
  }
  return spec.methods;
}

// Trials (in first-seen order) where every method has a row that is not skipped.
std::vector<PairedTrial> PairTrials(const std::vector<std::string>& methods, const std::vector<ResultRow>& rows) {
  std::map<std::string, size_t> method_index;
  for (size_t i = 0; i < methods.size(); ++i) method_index[methods[i]] = i;
  std::vector<std::string> order;
  std::map<std::string, PairedTrial> by_trial;
  for (const ResultRow& r : rows) {
    auto m = method_index.find(r.method);
    if (m == method_index.end() || r.status == RowStatus::kSkipped) continue;
    auto [it, inserted] = by_trial.try_emplace(r.trial_id);
    if (inserted) {
      order.push_back(r.trial_id);
      it->second.rows.assign(methods.size(), nullptr);
    }
    it->second.rows[m->second] = &r;
  }
  std::vector<PairedTrial> out;
  for (const std::string& id : order) {
    const PairedTrial& t = by_trial[id];
    if (std::all_of(t.rows.begin(), t.rows.end(), [](const ResultRow* r) { return r != nullptr; })) out.push_back(t);
  }
  return out;
}

// Quantity q of method m over `trials`: accuracy (q = 0 with a correctness field) or a median error.
std::optional<double> Quantity(const HeadToHead& h, const std::vector<const PairedTrial*>& trials, size_t q, size_t m) {
  if (trials.empty()) return std::nullopt;
  if (!h.correct_field.empty()) {
    if (q == 0) {
      double correct = 0.0;
      for (const PairedTrial* t : trials) correct += CorrectOf(*t->rows[m], h.correct_field);
      return correct / static_cast<double>(trials.size());
    }
    --q;
  }
  std::vector<double> errors;
  for (const PairedTrial* t : trials) {
    if (auto e = ErrorOf(*t->rows[m], h.error_fields[q])) errors.push_back(*e);
  }
  if (errors.empty()) return std::nullopt;
  return reports::Median(errors);
}

void FillSummary(const std::vector<PairedTrial>& trials, HeadToHead* h) {
  std::vector<const PairedTrial*> all;
  for (const PairedTrial& t : trials) all.push_back(&t);
  for (size_t m = 0; m < h->methods.size(); ++m) {
    reports::HeadToHeadMethod s;
    s.method = h->methods[m];
    s.trials = static_cast<int>(trials.size());
    size_t q = 0;
    if (!h->correct_field.empty()) {
      s.accuracy = Quantity(*h, all, q++, m);
      if (s.accuracy) {
        const int correct = static_cast<int>(std::lround(*s.accuracy * s.trials));
        const evaluators::Interval ci = evaluators::WilsonInterval(correct, s.trials);
        s.accuracy_low = ci.low;
        s.accuracy_high = ci.high;
      }
    }
    for (; q < h->quantities.size(); ++q) s.median_errors.push_back(Quantity(*h, all, q, m));
    h->summary.push_back(std::move(s));
  }
}

void FillClasses(const std::vector<PairedTrial>& trials, HeadToHead* h) {
  if (h->class_field.empty()) return;
  std::map<std::string, std::vector<const PairedTrial*>> by_class;
  for (const PairedTrial& t : trials) {
    auto it = t.rows[0]->labels.find(h->class_field);
    by_class[it == t.rows[0]->labels.end() ? std::string() : it->second].push_back(&t);
  }
  for (const auto& [label, members] : by_class) {
    reports::HeadToHeadClass c;
    c.label = label;
    c.trials = static_cast<int>(members.size());
    for (size_t q = 0; q < h->quantities.size(); ++q) {
      std::vector<std::optional<double>> per_method;
      for (size_t m = 0; m < h->methods.size(); ++m) per_method.push_back(Quantity(*h, members, q, m));
      c.values.push_back(std::move(per_method));
    }
    h->classes.push_back(std::move(c));
  }
}

reports::PairedTest McNemarPair(const HeadToHead& h, const std::vector<PairedTrial>& trials, size_t a, size_t b) {
  reports::PairedTest t;
  t.quantity = h.correct_field;
  t.test = "McNemar exact";
  int only_a = 0, only_b = 0, correct_a = 0, correct_b = 0;
  for (const PairedTrial& trial : trials) {
    const bool ca = CorrectOf(*trial.rows[a], h.correct_field) > 0, cb = CorrectOf(*trial.rows[b], h.correct_field) > 0;
    only_a += ca && !cb;
    only_b += cb && !ca;
    correct_a += ca;
    correct_b += cb;
  }
  t.pairs = static_cast<int>(trials.size());
  t.stat_a = only_a;
  t.stat_b = only_b;
  t.effect = trials.empty() ? 0.0 : static_cast<double>(correct_a - correct_b) / static_cast<double>(trials.size());
  t.p = evaluators::McNemarExactP(only_a, only_b);
  t.favours = only_a > only_b ? h.methods[a] : h.methods[b];  // kept only when significant (Finish)
  return t;
}

reports::PairedTest WilcoxonPair(const HeadToHead& h, const std::vector<PairedTrial>& trials, size_t e, size_t a,
                                 size_t b) {
  reports::PairedTest t;
  t.quantity = h.error_fields[e];
  t.effect_unit = h.error_units[e];
  std::vector<double> differences;
  for (const PairedTrial& trial : trials) {
    const auto ea = ErrorOf(*trial.rows[a], t.quantity), eb = ErrorOf(*trial.rows[b], t.quantity);
    if (ea && eb) differences.push_back(*ea - *eb);
  }
  const evaluators::SignedRankResult r = evaluators::WilcoxonSignedRank(differences);
  t.test = std::string("Wilcoxon signed-rank ") + (r.exact ? "exact" : "normal approx.");
  t.pairs = r.n;
  t.stat_a = r.w_plus;
  t.stat_b = r.w_minus;
  t.effect = differences.empty() ? 0.0 : reports::Median(differences);
  t.p = r.p;
  t.favours = r.w_plus > r.w_minus ? h.methods[b] : h.methods[a];  // lower error wins
  return t;
}

// Every pair per quantity, Holm-adjusted within the quantity; `favours` kept where significant.
void FillTests(const std::vector<PairedTrial>& trials, HeadToHead* h) {
  const size_t k = h->methods.size();
  const size_t quantities = (h->correct_field.empty() ? 0 : 1) + h->error_fields.size();
  for (size_t q = 0; q < quantities; ++q) {
    std::vector<reports::PairedTest> tests;
    for (size_t a = 0; a < k; ++a) {
      for (size_t b = a + 1; b < k; ++b) {
        const bool mcnemar = !h->correct_field.empty() && q == 0;
        tests.push_back(mcnemar ? McNemarPair(*h, trials, a, b)
                                : WilcoxonPair(*h, trials, q - (h->correct_field.empty() ? 0 : 1), a, b));
        tests.back().method_a = h->methods[a];
        tests.back().method_b = h->methods[b];
      }
    }
    std::vector<double> p;
    for (const auto& t : tests) p.push_back(t.p);
    const std::vector<double> holm = evaluators::HolmAdjust(p);
    for (size_t i = 0; i < tests.size(); ++i) {
      tests[i].p_holm = holm[i];
      if (!(holm[i] < kHeadToHeadAlpha)) tests[i].favours.clear();
      h->tests.push_back(std::move(tests[i]));
    }
  }
}

std::string Cell(const std::optional<double>& v) { return v ? reports::FormatNumber(*v) : std::string(); }

}  // namespace

Status CheckHeadToHeadFields(const HeadToHeadSpec& spec, const RowSchema* schema) {
  if (!schema) return spec.node.Error("this task family declares no row fields to compare");
  auto missing = [&](const std::string& key, const std::string& name, FieldKind kind) {
    const char* what = kind == FieldKind::kLabel ? "label" : "value";
    return spec.node.Child(key).value().Error("'" + name + "' is not a " + what + " field of this family's rows (" +
                                              what + " fields: " + DeclaredNames(*schema, kind) + ")");
  };
  if (!spec.correct.empty() && !FindField(*schema, spec.correct, FieldKind::kValue)) {
    return missing("correct", spec.correct, FieldKind::kValue);
  }
  for (const std::string& e : spec.errors) {
    if (!FindField(*schema, e, FieldKind::kValue)) return missing("errors", e, FieldKind::kValue);
  }
  if (!spec.class_label.empty() && !FindField(*schema, spec.class_label, FieldKind::kLabel)) {
    return missing("class", spec.class_label, FieldKind::kLabel);
  }
  return Status::Ok();
}

Result<HeadToHead> BuildHeadToHead(const HeadToHeadSpec& spec, const std::vector<ResultRow>& rows,
                                   const RowSchema* schema) {
  HeadToHead h;
  PB_ASSIGN_OR_RETURN(h.methods, ComparedMethods(spec, rows));
  h.correct_field = spec.correct;
  h.error_fields = spec.errors;
  h.class_field = spec.class_label;
  if (!h.correct_field.empty()) {
    h.quantities.push_back("accuracy");
    h.quantity_units.push_back("");
  }
  for (const std::string& e : h.error_fields) {
    const FieldSpec* f = schema ? FindField(*schema, e, FieldKind::kValue) : nullptr;
    h.error_units.push_back(f ? f->unit : "");
    h.quantities.push_back("median " + e);
    h.quantity_units.push_back(h.error_units.back());
  }
  const std::vector<PairedTrial> trials = PairTrials(h.methods, rows);
  h.trials = static_cast<int>(trials.size());
  FillSummary(trials, &h);
  FillClasses(trials, &h);
  FillTests(trials, &h);
  return h;
}

std::vector<reports::Table> HeadToHeadTables(const HeadToHead& h) {
  std::vector<reports::Table> out;
  reports::Table methods{"head_to_head_methods", "Head-to-head: methods on the paired trials", {"method", "trials"}, {}};
  if (!h.correct_field.empty()) {
    for (const char* c : {"accuracy", "accuracy_ci95_low", "accuracy_ci95_high"}) methods.columns.push_back(c);
  }
  for (const std::string& e : h.error_fields) methods.columns.push_back("median_" + e);
  for (const reports::HeadToHeadMethod& s : h.summary) {
    std::vector<std::string> row = {s.method, std::to_string(s.trials)};
    if (!h.correct_field.empty()) {
      for (const auto& v : {s.accuracy, s.accuracy_low, s.accuracy_high}) row.push_back(Cell(v));
    }
    for (const auto& v : s.median_errors) row.push_back(Cell(v));
    methods.rows.push_back(std::move(row));
  }
  out.push_back(std::move(methods));
  if (!h.class_field.empty()) {
    reports::Table classes{"head_to_head_classes", "Head-to-head: per " + h.class_field, {h.class_field, "trials"}, {}};
    for (const std::string& q : h.quantities) {
      for (const std::string& m : h.methods) classes.columns.push_back(q + "/" + m);
    }
    for (const reports::HeadToHeadClass& c : h.classes) {
      std::vector<std::string> row = {c.label, std::to_string(c.trials)};
      for (const auto& per_method : c.values) {
        for (const auto& v : per_method) row.push_back(Cell(v));
      }
      classes.rows.push_back(std::move(row));
    }
    out.push_back(std::move(classes));
  }
  reports::Table tests{"head_to_head_tests", "Head-to-head: paired tests",
                       {"quantity", "method_a", "method_b", "test", "pairs", "stat_a", "stat_b", "effect", "effect_unit", "p",
                        "p_holm", "favours"},
                       {}};
  for (const reports::PairedTest& t : h.tests) {
    tests.rows.push_back({t.quantity, t.method_a, t.method_b, t.test, std::to_string(t.pairs),
                          reports::FormatNumber(t.stat_a), reports::FormatNumber(t.stat_b),
                          reports::FormatNumber(t.effect), t.effect_unit, reports::FormatNumber(t.p),
                          reports::FormatNumber(t.p_holm), t.favours});
  }
  out.push_back(std::move(tests));
  return out;
}

}  // namespace perceptbench::experiments::kit
