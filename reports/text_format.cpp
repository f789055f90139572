#include "reports/text_format.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <system_error>

namespace perceptbench::reports {
namespace {

std::optional<std::string> NonFinite(double v) {
  if (std::isnan(v)) return std::string("nan");
  if (std::isinf(v)) return std::string(v > 0 ? "inf" : "-inf");
  return std::nullopt;
}

}  // namespace

std::string FormatNumber(double v) {
  if (auto s = NonFinite(v)) return *s;
  if (v == 0.0) return "0";  // also folds -0 into 0
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v, std::chars_format::general, 10);
  PB_CHECK(r.ec == std::errc()) << "to_chars failed";
  return std::string(buf, r.ptr);
}

std::string FormatFixed(double v, int decimals) {
  PB_CHECK(decimals >= 0 && decimals <= 17) << decimals;
  if (auto s = NonFinite(v)) return *s;
  char buf[400];  // fixed notation of 1e308 needs 309 digits + decimals
  auto r = std::to_chars(buf, buf + sizeof(buf), v, std::chars_format::fixed, decimals);
  PB_CHECK(r.ec == std::errc()) << "to_chars failed";
  std::string s(buf, r.ptr);
  // "-0.000" reads as a sign flip of nothing; print it as zero.
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

namespace {
// printf's text of a NaN or an infinity: the sign comes from the sign bit, also for NaN.
std::string PrintfNonFinite(double v) {
  const std::string body = std::isnan(v) ? "nan" : "inf";
  return std::signbit(v) ? "-" + body : body;
}
}  // namespace

std::string FormatFixedC(double v, int decimals) {
  PB_CHECK(decimals >= 0 && decimals <= 17) << decimals;
  if (!std::isfinite(v)) return PrintfNonFinite(v);
  char buf[400];  // fixed notation of 1e308 needs 309 digits + decimals
  const auto r = std::to_chars(buf, buf + sizeof(buf), v, std::chars_format::fixed, decimals);
  PB_CHECK(r.ec == std::errc()) << "to_chars failed";
  return std::string(buf, r.ptr);
}

std::string FormatGeneralC(double v, int significant) {
  PB_CHECK(significant >= 0 && significant <= 17) << significant;
  if (!std::isfinite(v)) return PrintfNonFinite(v);
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v, std::chars_format::general, std::max(significant, 1));
  PB_CHECK(r.ec == std::errc()) << "to_chars failed";
  return std::string(buf, r.ptr);
}

std::string FormatForPeople(double v) {
  if (auto s = NonFinite(v)) return *s;
  if (v == 0.0) return "0";
  if (std::fabs(v) < 1e4 && v == std::round(v)) return FormatFixed(v, 0);
  // Rounded to three significant digits: `scale` is the place value of the third digit.
  const int third_digit = static_cast<int>(std::floor(std::log10(std::fabs(v)))) - 2;
  const double scale = std::pow(10.0, third_digit);
  const double rounded = std::round(v / scale) * scale;
  if (std::fabs(rounded) >= 1e6 || std::fabs(rounded) < 1e-3) return FormatGeneralC(v, 3);
  std::string s = FormatFixed(rounded, std::max(0, -third_digit));
  if (s.find('.') != std::string::npos) {
    s.erase(s.find_last_not_of('0') + 1);
    if (s.back() == '.') s.pop_back();
  }
  return s == "-0" ? "0" : s;
}

double CanonicalNumber(double v) {
  if (!std::isfinite(v)) return v;
  return *ParseNumber(FormatNumber(v));
}

std::optional<double> ParseNumber(std::string_view s) {
  if (s.empty()) return std::nullopt;
  const char* begin = s.data();
  const char* end = s.data() + s.size();
  double v = 0.0;
  const auto r = std::from_chars(begin, end, v, std::chars_format::general);
  if (r.ec != std::errc() || r.ptr != end) return std::nullopt;
  return v;
}

std::optional<std::pair<double, double>> ParseNumberPair(std::string_view s) {
  const size_t open = s.find(" (");
  if (open == std::string_view::npos || s.size() < open + 4 || s.back() != ')') return std::nullopt;
  const auto a = ParseNumber(s.substr(0, open));
  const auto b = ParseNumber(s.substr(open + 2, s.size() - open - 3));
  if (!a || !b) return std::nullopt;
  return std::make_pair(*a, *b);
}

std::string CsvField(std::string_view s) {
  const bool needs_quotes = s.empty() || s.find_first_of(",\"\r\n") != std::string_view::npos ||
                            s.front() == ' ' || s.front() == '\t' || s.back() == ' ' ||
                            s.back() == '\t';
  if (!needs_quotes) return std::string(s);
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
  return out;
}

Result<std::vector<CsvRow>> ParseCsv(std::string_view text, const std::string& source) {
  std::vector<CsvRow> rows;
  CsvRow row;
  std::string field;
  bool quoted = false;      // the current field started with a quote
  bool in_quotes = false;   // inside the quoted part
  bool field_started = false;
  int line = 1;
  int field_line = 1;
  auto end_field = [&]() {
    if (quoted || !field.empty()) {
      row.emplace_back(field);
    } else {
      row.emplace_back(std::nullopt);
    }
    field.clear();
    quoted = false;
    field_started = false;
  };
  auto error = [&](int at, const std::string& what) {
    return InvalidInput(source + ":" + std::to_string(at) + ": " + what);
  };
  size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (in_quotes) {
      if (c == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"') {
          field += '"';
          i += 2;
          continue;
        }
        in_quotes = false;
        ++i;
        // Only a separator or a line end may follow a closing quote.
        if (i < text.size() && text[i] != ',' && text[i] != '\n' && text[i] != '\r') {
          return error(line, "unexpected text after a closing quote");
        }
        continue;
      }
      if (c == '\n') ++line;
      field += c;
      ++i;
      continue;
    }
    if (c == '"') {
      if (field_started) return error(line, "quote inside an unquoted field");
      quoted = in_quotes = field_started = true;
      field_line = line;
      ++i;
      continue;
    }
    if (c == ',') {
      end_field();
      ++i;
      continue;
    }
    if (c == '\r' || c == '\n') {
      end_field();
      rows.push_back(std::move(row));
      row.clear();
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      ++i;
      ++line;
      continue;
    }
    field += c;
    field_started = true;
    ++i;
  }
  if (in_quotes) return error(field_line, "unterminated quoted field");
  if (field_started || !row.empty()) {  // last line without a final newline
    end_field();
    rows.push_back(std::move(row));
  }
  return rows;
}

std::string HtmlEscape(std::string_view s) {
  std::string out;
  out.reserve(s.size() + s.size() / 8);
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string JsonForScript(const nlohmann::json& j) {
  // ensure_ascii keeps U+2028/U+2029 (line terminators in pre-ES2019 JavaScript) out of the text.
  const std::string text = j.dump(-1, ' ', /*ensure_ascii=*/true);
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '<':
        out += "\\u003c";
        break;
      case '>':
        out += "\\u003e";
        break;
      case '&':
        out += "\\u0026";
        break;
      default:
        out += c;
    }
  }
  return out;
}

namespace {
void FlattenInto(const nlohmann::json& j, const std::string& prefix,
                 std::vector<std::pair<std::string, std::string>>* out) {
  if (j.is_object() && !j.empty()) {
    for (const auto& item : j.items()) {
      FlattenInto(item.value(), prefix.empty() ? item.key() : prefix + "." + item.key(), out);
    }
    return;
  }
  if (j.is_array()) {
    const bool scalars = std::all_of(j.begin(), j.end(), [](const nlohmann::json& e) { return e.is_primitive(); });
    if (!scalars) {
      for (size_t i = 0; i < j.size(); ++i) FlattenInto(j[i], prefix + "[" + std::to_string(i) + "]", out);
      return;
    }
  }
  out->emplace_back(prefix, j.is_string() ? j.get<std::string>()
                                          : j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
}
}  // namespace

std::vector<std::pair<std::string, std::string>> FlattenJson(const nlohmann::json& j) {
  std::vector<std::pair<std::string, std::string>> out;
  FlattenInto(j, "", &out);
  return out;
}

double Median(std::vector<double> v) { return Percentile(std::move(v), 50.0); }

double Percentile(std::vector<double> v, double p) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const double rank = std::clamp(p, 0.0, 100.0) / 100.0 * static_cast<double>(v.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(rank));
  const size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (rank - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

}  // namespace perceptbench::reports
