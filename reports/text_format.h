// Locale-independent text building blocks shared by the CSV, JSON and HTML writers (reliability.md G12:
// fixed float formatting, C locale, every string escaped). Nothing here reads the global C or C++ locale:
// numbers go through std::to_chars / std::from_chars, which are locale-independent by specification.
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "datasets/core/status.h"

namespace perceptbench::reports {

/// Canonical text of a value: 10 significant digits, the shorter of fixed/scientific (like "%.10g" in
/// the C locale: 0.75, 12.5, 1e-05, 1234567), "nan", "inf", "-inf". Stable through ParseNumber:
/// FormatNumber(*ParseNumber(FormatNumber(x))) == FormatNumber(x), so a read-back-and-rewrite (merge)
/// reproduces the same bytes. 10 digits also hides last-bit noise from summation order.
std::string FormatNumber(double v);
/// Fixed notation with `decimals` digits after the point ("12.346" for 3), or "nan"/"inf"/"-inf".
/// Used for timing columns (milliseconds, 3 decimals = 1 microsecond).
std::string FormatFixed(double v, int decimals);
/// Exactly what "%.*f" prints in the C locale, whatever the process locale: like FormatFixed, but a
/// negative value that rounds to zero keeps its sign ("-0.00") and NaN prints "-nan" when its sign bit
/// is set (glibc; 0.0 / 0.0 is such a NaN on x86-64). Used for table cells and labels whose text
/// predates FormatFixed and must stay byte-identical. decimals in [0, 17].
std::string FormatFixedC(double v, int decimals);
/// Exactly what "%.*g" prints in the C locale ("%g" for the default 6 significant digits): 0.25, 1e-05,
/// 1.23457e+06, "-0", "nan"/"-nan", "inf"/"-inf". significant in [1, 17] (0 means 1, as in printf).
std::string FormatGeneralC(double v, int significant = 6);
/// A number for people (HTML pages; CSV and JSON keep FormatNumber's precision): three significant
/// digits, plain notation from 0.001 to 10^6 ("0.0945", "8.57", "12.3", "1230"), whole numbers below
/// 10^4 in full (counts such as 1512 views), "1.23e+06" / "4.5e-05" outside, "-0" as "0", and
/// "nan" / "inf" / "-inf".
std::string FormatForPeople(double v);
/// The double FormatNumber(v) denotes: what a writer stores so the JSON matches the CSV.
double CanonicalNumber(double v);
/// Parses a whole string as a number ("0.5", "-1e-3", "nan", "inf", "-inf"); nullopt on any junk,
/// including leading/trailing spaces or a decimal comma.
std::optional<double> ParseNumber(std::string_view s);

/// A table cell holding a number and a second one in parentheses, "<a> (<b>)" with one space (p15
/// Table II's "100.00 (37.50)": training and leave-one-out accuracy), as (a, b); nullopt otherwise.
std::optional<std::pair<double, double>> ParseNumberPair(std::string_view s);

/// One CSV field (RFC 4180): quoted when it holds a comma, quote, CR/LF, leading/trailing blank, or is
/// empty (an empty *value* is written `""` so it reads back distinct from an absent cell, written as
/// nothing); inner quotes are doubled.
std::string CsvField(std::string_view s);
/// An absent CSV cell (unquoted empty field) is nullopt; a quoted empty field is "".
using CsvRow = std::vector<std::optional<std::string>>;
/// Parses RFC 4180 CSV (LF or CRLF line ends, optional final newline). Errors name `source` and the
/// 1-based line: unterminated quote, a quote inside an unquoted field, text after a closing quote.
Result<std::vector<CsvRow>> ParseCsv(std::string_view text, const std::string& source);

/// Escapes & < > " ' for HTML text and attribute values.
std::string HtmlEscape(std::string_view s);
/// JSON text safe to embed inside an HTML <script> element: <, >, & and U+2028/U+2029 become \uXXXX
/// escapes (they can only occur inside JSON strings, so the value is unchanged).
std::string JsonForScript(const nlohmann::json& j);

/// Flattens a JSON value into ("a.b[2].c", text) pairs in key order: strings as themselves, other
/// scalars and arrays of scalars as compact JSON. Used for provenance tables and diffs.
std::vector<std::pair<std::string, std::string>> FlattenJson(const nlohmann::json& j);

/// Median of `v` (mean of the two middle values for an even count); NaN when empty.
double Median(std::vector<double> v);
/// Percentile `p` in [0, 100] by linear interpolation between closest ranks (NumPy's default
/// "linear" method); NaN when empty.
double Percentile(std::vector<double> v, double p);

}  // namespace perceptbench::reports
