// Explicit, name-keyed method registries, one per task family (DESIGN.md "Registration is explicit").
// RegisterBuiltinMethods (methods/register_builtin.h) fills them; there is no static
// self-registration (it silently disappears from static libraries).
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <exception>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "datasets/core/check.h"
#include "datasets/core/status.h"

namespace perceptbench {

/// True for a stable method name: [a-z][a-z0-9_]*, no "__", no trailing '_' (names appear verbatim
/// in CSV columns and experiment files).
inline bool IsValidMethodName(const std::string& name) {
  if (name.empty() || name.front() < 'a' || name.front() > 'z' || name.back() == '_') return false;
  for (size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    const bool ok = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
    if (!ok || (c == '_' && i + 1 < name.size() && name[i + 1] == '_')) return false;
  }
  return true;
}

/// Registry of the methods of one task family (Interface = ObjectClassifier, PoseEstimator,
/// SurfaceReconstructor, ...). Not thread-safe for Add; Create/Names/Has are const and may be called
/// concurrently once registration is done.
template <class Interface>
class MethodRegistry {
 public:
  /// Builds a method from its params (a JSON object; `null` or `{}` means all defaults). Unknown
  /// keys, wrong types and invalid values are errors naming the key (datasets/core/params_codec.h).
  using Factory = std::function<Result<std::unique_ptr<Interface>>(const nlohmann::json& params)>;

  /// `family` names the task family in messages, e.g. "classification".
  explicit MethodRegistry(std::string family) : family_(std::move(family)) {}

  /// Registers a method. REQUIRES (programmer errors, checked): IsValidMethodName(name), the name
  /// is not registered yet, and the factory is callable.
  void Add(const std::string& name, const std::string& description, Factory factory) {
    PB_CHECK(IsValidMethodName(name)) << "method name \"" << name << "\" is not stable snake_case";
    PB_CHECK(entries_.count(name) == 0) << family_ << " method \"" << name << "\" registered twice";
    PB_CHECK(static_cast<bool>(factory)) << "method \"" << name << "\" has no factory";
    entries_.emplace(name, Entry{description, std::move(factory)});
  }

  /// Creates the method `name` from `params`. Errors: an unknown name (kInvalidInput, the message
  /// lists the valid names), or the factory's error prefixed with `<family> method "<name>": `.
  /// A factory that throws is reported as kInternal, never propagated.
  Result<std::unique_ptr<Interface>> Create(const std::string& name, const nlohmann::json& params) const {
    const auto it = entries_.find(name);
    if (it == entries_.end()) {
      std::string valid;
      for (const auto& [n, e] : entries_) valid += (valid.empty() ? "" : ", ") + n;
      return InvalidInput("unknown " + family_ + " method \"" + name + "\"; valid names: " +
                          (valid.empty() ? std::string("(none registered)") : valid));
    }
    const std::string context = family_ + " method \"" + name + "\"";
    try {
      Result<std::unique_ptr<Interface>> made = it->second.factory(params);
      if (!made.ok()) return made.status().WithContext(context);
      PB_CHECK(made.value() != nullptr) << context << ": factory returned null";
      PB_CHECK(made.value()->Name() == name)
          << context << ": factory made a method named \"" << made.value()->Name() << "\"";
      return made;
    } catch (const std::exception& e) {
      return InternalError(context + ": factory threw: " + e.what());
    }
  }

  /// Registered names, sorted.
  std::vector<std::string> Names() const {
    std::vector<std::string> names;
    names.reserve(entries_.size());
    for (const auto& [n, e] : entries_) names.push_back(n);
    return names;
  }
  bool Has(const std::string& name) const { return entries_.count(name) > 0; }
  /// name -> one-line description, sorted (for `perceptbench list`).
  std::map<std::string, std::string> List() const {
    std::map<std::string, std::string> list;
    for (const auto& [n, e] : entries_) list.emplace(n, e.description);
    return list;
  }
  const std::string& family() const { return family_; }

 private:
  struct Entry {
    std::string description;
    Factory factory;
  };
  std::string family_;
  std::map<std::string, Entry> entries_;
};

}  // namespace perceptbench
