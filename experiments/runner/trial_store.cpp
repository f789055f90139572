#include "experiments/runner/trial_store.h"

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "datasets/core/atomic_file.h"
#include "datasets/core/sha256.h"

namespace perceptbench::experiments {

using nlohmann::json;

namespace {

// JSON has no NaN/Inf: non-finite values are written as null and read back as NaN.
json NumbersToJson(const std::map<std::string, double>& values) {
  json j = json::object();
  for (const auto& [k, v] : values) j[k] = std::isfinite(v) ? json(v) : json(nullptr);
  return j;
}

std::map<std::string, double> NumbersFromJson(const json& j) {
  std::map<std::string, double> out;
  for (const auto& [k, v] : j.items()) out[k] = v.is_null() ? std::nan("") : v.get<double>();
  return out;
}

}  // namespace

std::string TrialStore::PathFor(const std::string& trial_id) const {
  return (std::filesystem::path(dir_) / (Sha256Hex(trial_id).substr(0, 20) + ".json")).string();
}

Status TrialStore::Write(const StoredTrial& trial) const { return WriteFileAtomic(PathFor(trial.trial_id), RowsToJson(trial)); }

Result<std::optional<StoredTrial>> TrialStore::Read(const std::string& trial_id) const {
  const std::string path = PathFor(trial_id);
  auto text = ReadFile(path);
  if (!text.ok()) {
    if (text.status().code() == StatusCode::kNotFound) return std::optional<StoredTrial>();
    return text.status();
  }
  PB_ASSIGN_OR_RETURN(StoredTrial t, RowsFromJson(*text, path));
  if (t.trial_id != trial_id) return InvalidInput(path + ": holds trial '" + t.trial_id + "', expected '" + trial_id + "'");
  return std::optional<StoredTrial>(std::move(t));
}

Status TrialStore::Clear() const {
  std::error_code ec;
  std::filesystem::remove_all(dir_, ec);
  if (ec) return IoError(dir_ + ": cannot clear: " + ec.message());
  return Status::Ok();
}

std::string RowsToJson(const StoredTrial& trial) {
  json rows = json::array();
  for (const auto& r : trial.rows) {
    rows.push_back({{"trial_id", r.trial_id},
                    {"method", r.method},
                    {"status", reports::ToString(r.status)},
                    {"message", r.message},
                    {"labels", r.labels},
                    {"values", NumbersToJson(r.values)},
                    {"timings_ms", NumbersToJson(r.timings_ms)}});
  }
  json j = {{"trial_id", trial.trial_id}, {"config_hash", trial.config_hash}, {"rows", rows}};
  return j.dump(1);  // nlohmann writes doubles with round-trip precision
}

Result<StoredTrial> RowsFromJson(const std::string& text, const std::string& source) {
  try {
    const json j = json::parse(text);
    StoredTrial t;
    t.trial_id = j.at("trial_id").get<std::string>();
    t.config_hash = j.at("config_hash").get<std::string>();
    for (const auto& r : j.at("rows")) {
      reports::ResultRow row;
      row.trial_id = r.at("trial_id").get<std::string>();
      row.method = r.at("method").get<std::string>();
      const auto status = reports::ParseRowStatus(r.at("status").get<std::string>());
      if (!status) return InvalidInput(source + ": rows: unknown status '" + r.at("status").get<std::string>() + "'");
      row.status = *status;
      row.message = r.at("message").get<std::string>();
      row.labels = r.at("labels").get<std::map<std::string, std::string>>();
      row.values = NumbersFromJson(r.at("values"));
      row.timings_ms = NumbersFromJson(r.at("timings_ms"));
      t.rows.push_back(std::move(row));
    }
    return t;
  } catch (const json::exception& e) {
    return InvalidInput(source + ": corrupt trial file: " + e.what());
  }
}

}  // namespace perceptbench::experiments
