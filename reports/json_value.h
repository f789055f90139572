// A JSON value held behind a pointer, so that widely included headers (result_model.h) need only
// <nlohmann/json_fwd.hpp>. Translation units that read or write the value include <nlohmann/json.hpp>.
#pragma once

#include <memory>
#include <nlohmann/json_fwd.hpp>

namespace perceptbench::reports {

/// Owns one nlohmann::json. Copies are deep. A moved-from JsonValue may only be assigned to or destroyed.
class JsonValue {
 public:
  JsonValue();                      // an empty JSON object
  JsonValue(nlohmann::json value);  // NOLINT(google-explicit-constructor): a JSON value is a JsonValue
  JsonValue(const JsonValue& other);
  JsonValue(JsonValue&& other) noexcept;
  JsonValue& operator=(const JsonValue& other);
  JsonValue& operator=(JsonValue&& other) noexcept;
  ~JsonValue();

  nlohmann::json& operator*() { return *value_; }
  const nlohmann::json& operator*() const { return *value_; }
  nlohmann::json* operator->() { return value_.get(); }
  const nlohmann::json* operator->() const { return value_.get(); }

 private:
  std::unique_ptr<nlohmann::json> value_;
};

}  // namespace perceptbench::reports
