// JSON round-trip for Params structs that declare their fields once (DESIGN.md "Params are plain
// structs"). Include this in .cpp files only (it pulls in nlohmann/json.hpp); Params headers need
// nothing from it.
//
// A Params struct lists its fields in one member template:
//
//   struct VfhNnParams {
//     double voxel_leaf_m = 0.005;  // metres, ...
//     HistogramMetric metric = HistogramMetric::kChiSquare;
//     Status Validate() const;
//     template <class F> void VisitFields(F&& f) {
//       f("voxel_leaf_m", voxel_leaf_m);
//       f("metric", metric);
//     }
//   };
//
// and gets params::ToJson(p) and params::FromJson<VfhNnParams>(json). Field types: bool, integers,
// float/double, std::string, enums (with an ADL-visible EnumNames(E) listing value/name pairs, see
// below), std::vector of any of these, and nested structs that have VisitFields themselves (keys
// "outer.inner" in messages).
//
// FromJson starts from the struct's defaults and overrides the keys present (a missing key keeps its
// default, `null` means all defaults), then calls Validate(). Every error is InvalidInput and its
// message starts with the key path: "metric: unknown value \"l2\"; valid values: chi_square, l1",
// "voxel_leaf_m: expected a number, got string \"5mm\"", "voxel_sise_m: unknown key; valid keys: ...".
// Integers must be JSON integers (2.0 is rejected for an int field) within the field type's range;
// floats accept any JSON number.
#pragma once

#include <nlohmann/json.hpp>

#include <memory>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "datasets/core/check.h"
#include "datasets/core/json_fields.h"
#include "datasets/core/status.h"
#include "datasets/core/param_checks.h"

namespace perceptbench::params {

namespace internal {

struct FieldProbe {
  template <class T>
  void operator()(const char*, T&) {}
};

template <class T, class = void>
struct HasVisitFields : std::false_type {};
template <class T>
struct HasVisitFields<T, std::void_t<decltype(std::declval<T&>().VisitFields(std::declval<FieldProbe&>()))>>
    : std::true_type {};

// EnumNames(E{}) is found by argument-dependent lookup in the enum's namespace.
template <class E, class = void>
struct HasEnumNames : std::false_type {};
template <class E>
struct HasEnumNames<E, std::void_t<decltype(EnumNames(E{}))>> : std::true_type {};

template <class T>
struct IsVector : std::false_type {};
template <class T, class A>
struct IsVector<std::vector<T, A>> : std::true_type {};

template <class T>
inline constexpr bool kAlwaysFalse = false;

/// `string "abc"`, `number 2.5`, `object {...}` (value cut to 40 characters).
inline std::string Describe(const nlohmann::json& j) {
  std::string value = j.dump();
  if (value.size() > 40) value = value.substr(0, 37) + "...";
  return std::string(j.type_name()) + " " + value;
}

inline Status TypeError(const std::string& key, const std::string& expected, const nlohmann::json& j) {
  return FieldError(key, "expected " + expected + ", got " + Describe(j));
}

}  // namespace internal

/// "a, b, c" of an enum's names, in EnumNames order.
template <class E>
std::string EnumValidNames() {
  static_assert(internal::HasEnumNames<E>::value, "declare EnumNames(E) next to the enum");
  std::string names;
  for (const auto& [value, name] : EnumNames(E{})) names += (names.empty() ? "" : ", ") + std::string(name);
  return names;
}

/// The stable name of an enum value. REQUIRES: the value is listed in EnumNames (checked).
template <class E>
std::string EnumToString(E value) {
  static_assert(internal::HasEnumNames<E>::value, "declare EnumNames(E) next to the enum");
  for (const auto& [v, name] : EnumNames(E{})) {
    if (v == value) return std::string(name);
  }
  PB_CHECK(false) << "enum value " << static_cast<long long>(value) << " missing from EnumNames";
  return {};
}

/// Parses a stable name; InvalidInput "<key>: unknown value \"x\"; valid values: ..." otherwise.
template <class E>
Result<E> ParseEnum(const std::string& text, const std::string& key) {
  static_assert(internal::HasEnumNames<E>::value, "declare EnumNames(E) next to the enum");
  for (const auto& [v, name] : EnumNames(E{})) {
    if (text == name) return v;
  }
  return FieldError(key, "unknown value \"" + text + "\"; valid values: " + EnumValidNames<E>());
}

template <class P>
nlohmann::json ToJson(const P& params);
template <class P>
Status UpdateFromJson(const nlohmann::json& j, P* params, const std::string& prefix = "");

namespace internal {

template <class T>
nlohmann::json ValueToJson(const T& v) {
  if constexpr (HasVisitFields<T>::value) {
    return params::ToJson(v);
  } else if constexpr (std::is_enum_v<T>) {
    return EnumToString(v);
  } else if constexpr (IsVector<T>::value) {
    nlohmann::json array = nlohmann::json::array();
    for (const auto& e : v) array.push_back(ValueToJson(static_cast<typename T::value_type>(e)));
    return array;
  } else if constexpr (std::is_same_v<T, bool> || std::is_arithmetic_v<T> || std::is_same_v<T, std::string>) {
    return nlohmann::json(v);
  } else {
    static_assert(kAlwaysFalse<T>, "unsupported Params field type");
  }
}

template <class T>
Status ValueFromJson(const nlohmann::json& j, const std::string& key, T* out) {
  if constexpr (HasVisitFields<T>::value) {
    if (!j.is_object()) return TypeError(key, "an object", j);
    return params::UpdateFromJson(j, out, key + ".");
  } else if constexpr (std::is_enum_v<T>) {
    if (!j.is_string()) return TypeError(key, "a string (one of " + EnumValidNames<T>() + ")", j);
    Result<T> parsed = ParseEnum<T>(j.get<std::string>(), key);
    if (!parsed.ok()) return parsed.status();
    *out = parsed.value();
    return Status::Ok();
  } else if constexpr (std::is_same_v<T, bool>) {
    if (!j.is_boolean()) return TypeError(key, "true or false", j);
    *out = j.get<bool>();
    return Status::Ok();
  } else if constexpr (std::is_integral_v<T>) {
    if (!j.is_number_integer()) return TypeError(key, "an integer", j);
    const std::string range = "[" + std::to_string(std::numeric_limits<T>::min()) + ", " +
                              std::to_string(std::numeric_limits<T>::max()) + "]";
    if (j.is_number_unsigned()) {
      const uint64_t u = j.get<uint64_t>();
      if (u > static_cast<uint64_t>(std::numeric_limits<T>::max())) {
        return FieldError(key, "integer " + j.dump() + " out of range " + range);
      }
      *out = static_cast<T>(u);
    } else {
      const int64_t s = j.get<int64_t>();
      const bool too_small = std::is_signed_v<T> ? s < static_cast<int64_t>(std::numeric_limits<T>::min()) : s < 0;
      const bool too_large = s > 0 && static_cast<uint64_t>(s) > static_cast<uint64_t>(std::numeric_limits<T>::max());
      if (too_small || too_large) return FieldError(key, "integer " + j.dump() + " out of range " + range);
      *out = static_cast<T>(s);
    }
    return Status::Ok();
  } else if constexpr (std::is_floating_point_v<T>) {
    if (!j.is_number()) return TypeError(key, "a number", j);
    const double d = j.get<double>();
    if (std::abs(d) > static_cast<double>(std::numeric_limits<T>::max())) {
      return FieldError(key, "number " + j.dump() + " out of range");
    }
    *out = static_cast<T>(d);
    return Status::Ok();
  } else if constexpr (std::is_same_v<T, std::string>) {
    if (!j.is_string()) return TypeError(key, "a string", j);
    *out = j.get<std::string>();
    return Status::Ok();
  } else if constexpr (IsVector<T>::value) {
    if (!j.is_array()) return TypeError(key, "an array", j);
    T values;
    values.reserve(j.size());
    for (size_t i = 0; i < j.size(); ++i) {
      typename T::value_type element{};
      Status s = ValueFromJson(j[i], key + "[" + std::to_string(i) + "]", &element);
      if (!s.ok()) return s;
      values.push_back(element);
    }
    *out = std::move(values);
    return Status::Ok();
  } else {
    static_assert(kAlwaysFalse<T>, "unsupported Params field type");
  }
}

}  // namespace internal

/// Every field of `params` (nested structs as objects, enums as their names). Keys are sorted
/// (nlohmann::json is a sorted map). REQUIRES: VisitFields lists each key once (checked).
template <class P>
nlohmann::json ToJson(const P& params) {
  static_assert(internal::HasVisitFields<P>::value, "Params need template <class F> void VisitFields(F&&)");
  P copy = params;  // VisitFields is non-const (one field list serves reading and writing)
  nlohmann::json j = nlohmann::json::object();
  copy.VisitFields([&j](const char* key, auto& field) {
    PB_CHECK(!j.contains(key)) << "Params field \"" << key << "\" listed twice in VisitFields";
    j[key] = internal::ValueToJson(field);
  });
  return j;
}

/// The keys VisitFields lists, in declaration order.
template <class P>
std::vector<std::string> FieldNames() {
  P probe{};
  std::vector<std::string> names;
  probe.VisitFields([&names](const char* key, auto&) { names.emplace_back(key); });
  return names;
}

/// Overrides the fields of `*params` present in `j` (an object; top level: `null` = nothing). Keys
/// in messages are `prefix + key`. Does not call Validate. On error `*params` may be partly updated.
template <class P>
Status UpdateFromJson(const nlohmann::json& j, P* params, const std::string& prefix) {
  static_assert(internal::HasVisitFields<P>::value, "Params need template <class F> void VisitFields(F&&)");
  if (j.is_null() && prefix.empty()) return Status::Ok();
  if (!j.is_object()) {
    return internal::TypeError(prefix.empty() ? std::string("params") : prefix.substr(0, prefix.size() - 1),
                               "an object", j);
  }
  std::vector<std::string> keys;
  params->VisitFields([&keys](const char* key, auto&) { keys.emplace_back(key); });
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (std::find(keys.begin(), keys.end(), it.key()) == keys.end()) {
      std::vector<std::string> sorted = keys;
      std::sort(sorted.begin(), sorted.end());
      std::string valid;
      for (const auto& k : sorted) valid += (valid.empty() ? "" : ", ") + k;
      return FieldError(prefix + it.key(), "unknown key; valid keys: " + valid);
    }
  }
  Status status;
  params->VisitFields([&](const char* key, auto& field) {
    if (!status.ok()) return;
    const auto found = j.find(key);
    if (found == j.end()) return;
    status = internal::ValueFromJson(*found, prefix + key, &field);
  });
  return status;
}

/// Defaults, overridden by `j`, then Validate(). The one call a method factory makes.
template <class P>
Result<P> FromJson(const nlohmann::json& j) {
  P params{};
  Status s = UpdateFromJson(j, &params);
  if (!s.ok()) return s;
  s = params.Validate();
  if (!s.ok()) return s;
  return params;
}

/// The canonical JSON text of `params` (sorted keys, exact numbers): provenance and cache keys.
template <class P>
std::string ToJsonText(const P& params) {
  return ToJson(params).dump();
}

/// Parses `text` (a JSON object; YAML reaches it through ConfigNode::ToJsonText()), overrides the
/// defaults with the keys present, then Validate(). Errors name "<where>.<key>: ..." (unknown keys,
/// wrong types) or "<where>: ..." (Validate).
template <class P>
Result<P> FromJsonText(const std::string& text, const std::string& where) {
  Result<nlohmann::json> j = json_fields::ParseObject(text, where);
  if (!j.ok()) return j.status();
  P params{};
  Status s = UpdateFromJson(*j, &params, where + ".");
  if (!s.ok()) return s;
  s = params.Validate();
  if (!s.ok()) return s.WithContext(where);
  return params;
}

/// The whole factory of a method built from one Params struct (what MethodRegistry::Add wants):
/// FromJson<P>(j), then Impl(params) as an Interface.
template <class Interface, class Impl, class P>
Result<std::unique_ptr<Interface>> CreateMethod(const nlohmann::json& j) {
  Result<P> params = FromJson<P>(j);
  if (!params.ok()) return params.status();
  return std::unique_ptr<Interface>(std::make_unique<Impl>(params.value()));
}

}  // namespace perceptbench::params
