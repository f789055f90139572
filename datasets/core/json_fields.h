// Strict JSON <-> params helpers (internal to the params JSON codecs; includes nlohmann/json).
// Every error names the location as "<where>.<key>"; unknown keys are errors listing the known ones.
#pragma once

#include <nlohmann/json.hpp>

#include <set>
#include <string>
#include <utility>
#include <vector>

#include "datasets/core/status.h"

namespace perceptbench::json_fields {

/// Parses `text` as a JSON object (error naming `where` otherwise).
inline Result<nlohmann::json> ParseObject(const std::string& text, const std::string& where) {
  nlohmann::json j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return InvalidInput(where + ": not valid JSON");
  if (!j.is_object()) return InvalidInput(where + ": expected a JSON object");
  return j;
}

/// Reads fields of one JSON object into a params struct; remembers the first error.
class Reader {
 public:
  Reader(const nlohmann::json& j, std::string where) : j_(j), where_(std::move(where)) {
    if (!j_.is_object()) Fail("", "expected an object");
  }

  void Double(const char* key, double* out) {
    const nlohmann::json* v = Get(key);
    if (v == nullptr) return;
    if (!v->is_number()) return Fail(key, "expected a number");
    *out = v->get<double>();
  }
  void Int(const char* key, int* out) {
    const nlohmann::json* v = Get(key);
    if (v == nullptr) return;
    if (!v->is_number_integer()) return Fail(key, "expected an integer");
    const long long x = v->get<long long>();
    if (x < -2147483647LL || x > 2147483647LL) return Fail(key, "integer out of range");
    *out = static_cast<int>(x);
  }
  void Bool(const char* key, bool* out) {
    const nlohmann::json* v = Get(key);
    if (v == nullptr) return;
    if (!v->is_boolean()) return Fail(key, "expected true or false");
    *out = v->get<bool>();
  }
  void String(const char* key, std::string* out) {
    const nlohmann::json* v = Get(key);
    if (v == nullptr) return;
    if (!v->is_string()) return Fail(key, "expected a string");
    *out = v->get<std::string>();
  }
  void DoubleList(const char* key, std::vector<double>* out) {
    const nlohmann::json* v = Get(key);
    if (v == nullptr) return;
    if (!v->is_array()) return Fail(key, "expected a list of numbers");
    std::vector<double> r;
    for (const auto& e : *v) {
      if (!e.is_number()) return Fail(key, "expected a list of numbers");
      r.push_back(e.get<double>());
    }
    *out = std::move(r);
  }
  template <typename E>
  void Enum(const char* key, E* out, const std::vector<std::pair<std::string, E>>& names) {
    const nlohmann::json* v = Get(key);
    if (v == nullptr) return;
    std::string valid;
    for (const auto& [name, value] : names) {
      if (v->is_string() && v->get<std::string>() == name) {
        *out = value;
        return;
      }
      valid += (valid.empty() ? "" : ", ") + name;
    }
    Fail(key, "expected one of: " + valid);
  }
  /// A nested object (nullptr when absent or on error); its keys are checked by the nested Reader.
  const nlohmann::json* Object(const char* key) {
    const nlohmann::json* v = Get(key);
    if (v != nullptr && !v->is_object()) {
      Fail(key, "expected an object");
      return nullptr;
    }
    return v;
  }
  /// Records an error found by the caller (e.g. from a nested reader).
  void Merge(const Status& s) {
    if (status_.ok() && !s.ok()) status_ = s;
  }
  const std::string& where() const { return where_; }

  /// The first error, else an error for any key that was never read (listing the known keys).
  Status Finish() const {
    if (!status_.ok()) return status_;
    for (auto it = j_.begin(); it != j_.end(); ++it) {
      if (!known_.count(it.key())) {
        std::string list;
        for (const auto& k : known_) list += (list.empty() ? "" : ", ") + k;
        return InvalidInput(where_ + ": unknown key '" + it.key() + "' (known: " + list + ")");
      }
    }
    return Status::Ok();
  }

 private:
  const nlohmann::json* Get(const char* key) {
    known_.insert(key);
    if (!status_.ok() || !j_.is_object()) return nullptr;
    auto it = j_.find(key);
    return it == j_.end() ? nullptr : &*it;
  }
  void Fail(const std::string& key, const std::string& why) {
    if (status_.ok()) status_ = InvalidInput(where_ + (key.empty() ? "" : "." + key) + ": " + why);
  }

  const nlohmann::json& j_;
  std::string where_;
  std::set<std::string> known_;
  Status status_;
};

}  // namespace perceptbench::json_fields
