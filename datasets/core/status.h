// Status and Result<T>: how bad input (config, file, parameter) is reported.
// Programmer errors use PB_CHECK (check.h) instead. See DESIGN.md "Errors".
#pragma once

#include <optional>
#include <string>
#include <utility>

#include "datasets/core/check.h"

namespace perceptbench {

/// Error categories. Exit code 2 for kInvalidInput/kNotFound at the CLI.
enum class StatusCode { kOk = 0, kInvalidInput, kNotFound, kIoError, kInternal, kUnavailable };

/// A success or a one-line message naming the file, key or line at fault.
class Status {
 public:
  Status() = default;
  Status(StatusCode code, std::string message) : code_(code), message_(std::move(message)) {}
  static Status Ok() { return Status(); }

  bool ok() const { return code_ == StatusCode::kOk; }
  StatusCode code() const { return code_; }
  const std::string& message() const { return message_; }
  /// Prefixes context, e.g. Status.WithContext("models/a.obj") -> "models/a.obj: <message>".
  Status WithContext(const std::string& context) const {
    return ok() ? *this : Status(code_, context + ": " + message_);
  }

 private:
  StatusCode code_ = StatusCode::kOk;
  std::string message_;
};

inline Status InvalidInput(std::string m) { return Status(StatusCode::kInvalidInput, std::move(m)); }
inline Status NotFound(std::string m) { return Status(StatusCode::kNotFound, std::move(m)); }
inline Status IoError(std::string m) { return Status(StatusCode::kIoError, std::move(m)); }
inline Status Unavailable(std::string m) { return Status(StatusCode::kUnavailable, std::move(m)); }
inline Status InternalError(std::string m) { return Status(StatusCode::kInternal, std::move(m)); }

/// A value or a non-ok Status. Access value() only when ok() (checked).
template <typename T>
class Result {
 public:
  Result(T value) : value_(std::move(value)) {}  // NOLINT: implicit by design
  Result(Status status) : status_(std::move(status)) {  // NOLINT: implicit by design
    PB_CHECK(!status_.ok()) << "Result constructed from an ok Status without a value";
  }
  bool ok() const { return status_.ok(); }
  const Status& status() const { return status_; }
  const T& value() const& {
    PB_CHECK(ok()) << status_.message();
    return *value_;
  }
  T& value() & {
    PB_CHECK(ok()) << status_.message();
    return *value_;
  }
  T&& value() && {
    PB_CHECK(ok()) << status_.message();
    return std::move(*value_);
  }
  const T* operator->() const { return &value(); }
  T* operator->() { return &value(); }
  const T& operator*() const { return value(); }
  T& operator*() { return value(); }

 private:
  Status status_;
  std::optional<T> value_;
};

}  // namespace perceptbench

/// Returns early from a function returning Status or Result<T> when `expr` is not ok.
#define PB_RETURN_IF_ERROR(expr)               \
  do {                                         \
    ::perceptbench::Status pb_status_ = (expr); \
    if (!pb_status_.ok()) return pb_status_;   \
  } while (0)

#define PB_CONCAT_INNER_(a, b) a##b
#define PB_CONCAT_(a, b) PB_CONCAT_INNER_(a, b)
/// `PB_ASSIGN_OR_RETURN(auto x, MakeX());` unwraps a Result or returns its Status.
#define PB_ASSIGN_OR_RETURN(lhs, expr) PB_ASSIGN_OR_RETURN_IMPL_(PB_CONCAT_(pb_result_, __LINE__), lhs, expr)
#define PB_ASSIGN_OR_RETURN_IMPL_(tmp, lhs, expr) \
  auto tmp = (expr);                              \
  if (!tmp.ok()) return tmp.status();             \
  lhs = std::move(tmp).value()
