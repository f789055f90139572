#include "experiments/families/kit/row_index.h"

#include <algorithm>
#include <cmath>

namespace perceptbench::experiments::kit {
namespace {

template <class Field>
std::optional<FieldSummary> SummarizeField(const RowRefs& rows, const Field& field) {
  double s = 0, s2 = 0;
  size_t k = 0;
  for (const reports::ResultRow* r : rows) {
    const std::optional<double> v = field.Get(*r);
    if (!v) continue;
    s += *v;
    s2 += *v * *v;
    ++k;
  }
  if (k == 0) return std::nullopt;
  FieldSummary out;
  out.n = k;
  out.mean = s / k;
  out.sd = k > 1 ? std::sqrt(std::max(0.0, (s2 - s * s / k) / (k - 1))) : 0.0;
  return out;
}

}  // namespace

std::optional<FieldSummary> Summarize(const RowRefs& rows, const ValueField& field) {
  return SummarizeField(rows, field);
}

std::optional<FieldSummary> Summarize(const RowRefs& rows, const TimingField& field) {
  return SummarizeField(rows, field);
}

double Sum(const RowRefs& rows, const ValueField& field) {
  double s = 0;
  for (const reports::ResultRow* r : rows) s += field.Get(*r).value_or(0.0);
  return s;
}

std::vector<double> Collect(const RowRefs& rows, const TimingField& field) {
  std::vector<double> out;
  for (const reports::ResultRow* r : rows) {
    if (const auto v = field.Get(*r)) out.push_back(*v);
  }
  return out;
}

RowRefs Where(const RowRefs& rows, const LabelField& label, const std::string& value) {
  RowRefs out;
  for (const reports::ResultRow* r : rows) {
    if (label.Get(*r) == value) out.push_back(r);
  }
  return out;
}

RowRefs Where(const RowRefs& rows, const ValueField& field, double value) {
  RowRefs out;
  for (const reports::ResultRow* r : rows) {
    const std::optional<double> v = field.Get(*r);
    if (v && *v == value) out.push_back(r);
  }
  return out;
}

RowIndex::RowIndex(const std::vector<reports::ResultRow>& rows, const LabelField* group) {
  for (const reports::ResultRow& r : rows) {
    if (r.status == reports::RowStatus::kOk) {
      ok_[r.method][group ? group->Get(r) : ""].push_back(&r);
    } else if (r.status == reports::RowStatus::kFailed) {
      ++failed_[r.method];
      failed_rows_[r.method][group ? group->Get(r) : ""].push_back(&r);
    }
  }
}

namespace {

const RowRefs& Find(const std::map<std::string, std::map<std::string, RowRefs>>& rows, const std::string& method,
                    const std::string& group) {
  static const RowRefs kNone;
  auto m = rows.find(method);
  if (m == rows.end()) return kNone;
  auto g = m->second.find(group);
  return g == m->second.end() ? kNone : g->second;
}

}  // namespace

const RowRefs& RowIndex::Ok(const std::string& method, const std::string& group) const {
  return Find(ok_, method, group);
}

const RowRefs& RowIndex::FailedRows(const std::string& method, const std::string& group) const {
  return Find(failed_rows_, method, group);
}

RowRefs RowIndex::AllOk(const std::string& method) const {
  RowRefs out;
  auto m = ok_.find(method);
  if (m == ok_.end()) return out;
  for (const auto& [g, rows] : m->second) out.insert(out.end(), rows.begin(), rows.end());
  return out;
}

std::vector<std::string> RowIndex::Groups(const std::string& method) const {
  std::vector<std::string> out;
  auto m = ok_.find(method);
  if (m == ok_.end()) return out;
  for (const auto& [g, rows] : m->second) out.push_back(g);
  return out;
}

int RowIndex::Failed(const std::string& method) const {
  auto it = failed_.find(method);
  return it == failed_.end() ? 0 : it->second;
}

}  // namespace perceptbench::experiments::kit
