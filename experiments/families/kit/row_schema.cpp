#include "experiments/families/kit/row_schema.h"

namespace perceptbench::experiments::kit {

std::optional<double> ValueField::Get(const reports::ResultRow& row) const {
  auto it = row.values.find(key_);
  if (it == row.values.end()) return std::nullopt;
  return it->second;
}

const std::string& LabelField::Get(const reports::ResultRow& row) const {
  static const std::string kEmpty;
  auto it = row.labels.find(key_);
  return it == row.labels.end() ? kEmpty : it->second;
}

std::optional<double> TimingField::Get(const reports::ResultRow& row) const {
  auto it = row.timings_ms.find(key_);
  if (it == row.timings_ms.end()) return std::nullopt;
  return it->second;
}

namespace {

std::vector<std::pair<std::string, double>> PrefixEntries(const std::map<std::string, double>& map,
                                                          const std::string& prefix) {
  std::vector<std::pair<std::string, double>> out;
  for (auto it = map.lower_bound(prefix); it != map.end() && it->first.compare(0, prefix.size(), prefix) == 0; ++it) {
    out.emplace_back(it->first.substr(prefix.size()), it->second);
  }
  return out;
}

}  // namespace

std::vector<std::pair<std::string, double>> Entries(const reports::ResultRow& row,
                                                    const KeyedField<ValueField>& family) {
  return PrefixEntries(row.values, family.prefix());
}

std::vector<std::pair<std::string, double>> Entries(const reports::ResultRow& row,
                                                    const KeyedField<TimingField>& family) {
  return PrefixEntries(row.timings_ms, family.prefix());
}

void RowSchema::Declare(FieldSpec spec) {
  for (const FieldSpec& f : fields_) {
    PB_CHECK(!(f.name == spec.name && f.kind == spec.kind)) << "row field '" << spec.name << "' declared twice";
  }
  fields_.push_back(std::move(spec));
}

LabelField RowSchema::Label(const std::string& name, const std::string& description) {
  Declare({name, FieldKind::kLabel, "", description, false, ""});
  return LabelField(name);
}

ValueField RowSchema::Value(const std::string& name, const std::string& unit, const std::string& description) {
  Declare({name, FieldKind::kValue, unit, description, false, ""});
  return ValueField(name);
}

TimingField RowSchema::Timing(const std::string& name, const std::string& description) {
  Declare({name, FieldKind::kTiming, "ms", description, false, ""});
  return TimingField(name);
}

KeyedField<ValueField> RowSchema::ValueFamily(const std::string& prefix, const std::string& pattern,
                                              const std::string& unit, const std::string& description) {
  Declare({pattern, FieldKind::kValue, unit, description, true, prefix});
  return KeyedField<ValueField>(prefix);
}

KeyedField<TimingField> RowSchema::TimingFamily(const std::string& prefix, const std::string& pattern,
                                                const std::string& description) {
  Declare({pattern, FieldKind::kTiming, "ms", description, true, prefix});
  return KeyedField<TimingField>(prefix);
}

bool RowSchema::Declared(const std::string& key, FieldKind kind) const {
  for (const FieldSpec& f : fields_) {
    if (f.kind != kind) continue;
    if (f.keyed ? key.compare(0, f.prefix.size(), f.prefix) == 0 : key == f.name) return true;
  }
  return false;
}

Status RowSchema::CheckRow(const reports::ResultRow& row) const {
  auto undeclared = [&](const char* kind, const std::string& key) {
    return InternalError("row " + row.trial_id + " / " + row.method + ": " + kind + " '" + key +
                         "' is not declared in the family's row schema");
  };
  for (const auto& [key, v] : row.labels) {
    if (!Declared(key, FieldKind::kLabel)) return undeclared("label", key);
  }
  for (const auto& [key, v] : row.values) {
    if (!Declared(key, FieldKind::kValue)) return undeclared("value", key);
  }
  for (const auto& [key, v] : row.timings_ms) {
    if (!Declared(key, FieldKind::kTiming)) return undeclared("timing", key);
  }
  return Status::Ok();
}

}  // namespace perceptbench::experiments::kit
