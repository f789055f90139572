// Small helpers for Params::Validate(): each returns ok or an InvalidInput whose message starts with
// the field's key, e.g. "normal_radius_m: must be > 0 (got -0.01)". PCL- and JSON-free.
#pragma once

#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

#include "datasets/core/status.h"

namespace perceptbench::params {

/// "<value>" with up to 10 significant digits (for messages).
inline std::string FormatNumber(double value) {
  std::ostringstream os;
  os << std::setprecision(10) << value;
  return os.str();
}

/// InvalidInput("<key>: <what>").
inline Status FieldError(const std::string& key, const std::string& what) {
  return InvalidInput(key + ": " + what);
}

/// A nested struct's Validate() result with its key prepended, so messages keep the key-path form of
/// parse errors: Nested("vfh", "voxel_leaf_m: must be ...") -> "vfh.voxel_leaf_m: must be ...".
inline Status Nested(const std::string& key, const Status& status) {
  return status.ok() ? status : Status(status.code(), key + "." + status.message());
}

inline Status RequireFinite(const std::string& key, double value) {
  if (std::isfinite(value)) return Status::Ok();
  return FieldError(key, "must be finite (got " + FormatNumber(value) + ")");
}

/// value > lower (and finite).
inline Status RequireGreater(const std::string& key, double value, double lower) {
  if (std::isfinite(value) && value > lower) return Status::Ok();
  return FieldError(key, "must be > " + FormatNumber(lower) + " (got " + FormatNumber(value) + ")");
}

/// value >= lower (and finite).
inline Status RequireAtLeast(const std::string& key, double value, double lower) {
  if (std::isfinite(value) && value >= lower) return Status::Ok();
  return FieldError(key, "must be >= " + FormatNumber(lower) + " (got " + FormatNumber(value) + ")");
}

/// lower <= value <= upper (and finite).
inline Status RequireInRange(const std::string& key, double value, double lower, double upper) {
  if (std::isfinite(value) && value >= lower && value <= upper) return Status::Ok();
  return FieldError(key, "must be in [" + FormatNumber(lower) + ", " + FormatNumber(upper) + "] (got " +
                             FormatNumber(value) + ")");
}

}  // namespace perceptbench::params
