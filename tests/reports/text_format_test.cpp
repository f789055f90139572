#include "reports/text_format.h"

#include <gtest/gtest.h>

#include <clocale>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

namespace perceptbench::reports {
namespace {

TEST(FormatNumberTest, TenSignificantDigitsCLocale) {
  EXPECT_EQ(FormatNumber(0.0), "0");
  EXPECT_EQ(FormatNumber(-0.0), "0");
  EXPECT_EQ(FormatNumber(0.75), "0.75");
  EXPECT_EQ(FormatNumber(0.1 + 0.2), "0.3");
  EXPECT_EQ(FormatNumber(1.0 / 3.0), "0.3333333333");
  EXPECT_EQ(FormatNumber(12.5), "12.5");
  EXPECT_EQ(FormatNumber(1234567.0), "1234567");
  EXPECT_EQ(FormatNumber(1e-5), "1e-05");
  EXPECT_EQ(FormatNumber(-2.5e20), "-2.5e+20");
  EXPECT_EQ(FormatNumber(std::nan("")), "nan");
  EXPECT_EQ(FormatNumber(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(FormatNumber(-std::numeric_limits<double>::infinity()), "-inf");
}

TEST(FormatNumberTest, StableThroughParse) {
  for (double v : {1.0 / 3.0, 2.0 / 3.0, 1e-300, 123456789.123456789, -7.77e-9, 0.1 + 0.2}) {
    const std::string once = FormatNumber(v);
    EXPECT_EQ(FormatNumber(*ParseNumber(once)), once);
    EXPECT_EQ(FormatNumber(CanonicalNumber(v)), once);
  }
}

TEST(FormatForPeopleTest, ThreeSignificantDigitsPlainWherePossible) {
  EXPECT_EQ(FormatForPeople(0.09453120573), "0.0945");  // issue 16's examples
  EXPECT_EQ(FormatForPeople(8.568215167), "8.57");
  EXPECT_EQ(FormatForPeople(12.34), "12.3");
  EXPECT_EQ(FormatForPeople(-12.34), "-12.3");
  EXPECT_EQ(FormatForPeople(0.5), "0.5");       // no trailing zeros
  EXPECT_EQ(FormatForPeople(0.99996), "1");
  EXPECT_EQ(FormatForPeople(999.96), "1000");
  EXPECT_EQ(FormatForPeople(1234.5), "1230");
  EXPECT_EQ(FormatForPeople(19124.0), "19100");
  EXPECT_EQ(FormatForPeople(1512.0), "1512");  // whole numbers below 10^4: counts, in full
  EXPECT_EQ(FormatForPeople(31.0), "31");
  EXPECT_EQ(FormatForPeople(0.0012345), "0.00123");
  EXPECT_EQ(FormatForPeople(4.5e-5), "4.5e-05");
  EXPECT_EQ(FormatForPeople(1.2345e7), "1.23e+07");
  EXPECT_EQ(FormatForPeople(-0.0), "0");
  EXPECT_EQ(FormatForPeople(-0.00001), "-1e-05");
  EXPECT_EQ(FormatForPeople(std::nan("")), "nan");
  EXPECT_EQ(FormatForPeople(-INFINITY), "-inf");
}

TEST(FormatFixedTest, Decimals) {
  EXPECT_EQ(FormatFixed(12.34567, 3), "12.346");
  EXPECT_EQ(FormatFixed(1000.0, 3), "1000.000");
  EXPECT_EQ(FormatFixed(-0.0001, 3), "0.000");
  EXPECT_EQ(FormatFixed(std::nan(""), 3), "nan");
}

// What the C library prints for `format` (one double argument after an int precision).
std::string Printf(const char* format, int precision, double v) {
  char buf[512];
  std::snprintf(buf, sizeof(buf), format, precision, v);
  return buf;
}

// Values the table formatters see: ties at every precision, signed zeros and near-zeros, NaN of both
// signs, infinities, large and tiny magnitudes, and 2000 seeded random values over 1e-6..1e6.
std::vector<double> PrintfProbeValues() {
  std::vector<double> v = {0.0,   -0.0,  0.5,    1.5,    2.5,     -2.5,   0.125,  0.375,   0.045,
                           1.005, 2.675, -0.001, -0.004, -0.0049, 0.9999, 99.995, 1e-7,    -1e-7,
                           1e15,  1e21,  1e300,  -1e300, 5e-324,  0.1,    1.0 / 3, 2.0 / 3, 123456.789};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  v.push_back(nan);
  v.push_back(-nan);
  v.push_back(std::numeric_limits<double>::infinity());
  v.push_back(-std::numeric_limits<double>::infinity());
  std::mt19937_64 rng(20110509);
  std::uniform_real_distribution<double> exponent(-6.0, 6.0);
  for (int i = 0; i < 2000; ++i) {
    const double x = std::pow(10.0, exponent(rng));
    v.push_back(i % 2 ? x : -x);
  }
  return v;
}

TEST(FormatFixedCTest, MatchesPrintfInTheCLocale) {
  ASSERT_NE(std::setlocale(LC_NUMERIC, "C"), nullptr);
  for (double v : PrintfProbeValues()) {
    for (int decimals = 0; decimals <= 6; ++decimals) {
      EXPECT_EQ(FormatFixedC(v, decimals), Printf("%.*f", decimals, v)) << v << " with " << decimals << " decimals";
    }
  }
}

TEST(FormatFixedCTest, KeepsTheSignsFormatFixedDrops) {
  EXPECT_EQ(FormatFixedC(-0.0001, 3), "-0.000");
  EXPECT_EQ(FormatFixed(-0.0001, 3), "0.000");
  EXPECT_EQ(FormatFixedC(-std::numeric_limits<double>::quiet_NaN(), 2), "-nan");
  EXPECT_EQ(FormatFixedC(std::numeric_limits<double>::quiet_NaN(), 2), "nan");
  EXPECT_EQ(FormatFixedC(2.5, 0), "2");  // ties to even, as printf
  EXPECT_EQ(FormatFixedC(0.125, 2), "0.12");
}

TEST(FormatGeneralCTest, MatchesPrintfInTheCLocale) {
  ASSERT_NE(std::setlocale(LC_NUMERIC, "C"), nullptr);
  for (double v : PrintfProbeValues()) {
    for (int significant : {1, 3, 6, 10, 17}) {
      EXPECT_EQ(FormatGeneralC(v, significant), Printf("%.*g", significant, v)) << v << " with " << significant;
    }
  }
  EXPECT_EQ(FormatGeneralC(1.5), "1.5");
  EXPECT_EQ(FormatGeneralC(1e-5), "1e-05");
  EXPECT_EQ(FormatGeneralC(1234567.0), "1.23457e+06");
}

TEST(FormatFixedCTest, IgnoresTheProcessLocale) {
  // A locale with a decimal comma, where one is installed; printf would print "0,50" there.
  const char* found = nullptr;
  for (const char* name : {"de_DE.UTF-8", "de_DE.utf8", "fr_FR.UTF-8", "fr_FR.utf8"}) {
    if ((found = std::setlocale(LC_NUMERIC, name)) != nullptr) break;
  }
  const std::string fixed = FormatFixedC(0.5, 2);
  const std::string general = FormatGeneralC(0.5);
  std::setlocale(LC_NUMERIC, "C");
  EXPECT_EQ(fixed, "0.50") << (found ? found : "no decimal-comma locale installed");
  EXPECT_EQ(general, "0.5");
}

TEST(ParseNumberTest, WholeStringOnly) {
  EXPECT_EQ(*ParseNumber("0.5"), 0.5);
  EXPECT_EQ(*ParseNumber("-1e-3"), -1e-3);
  EXPECT_TRUE(std::isnan(*ParseNumber("nan")));
  EXPECT_TRUE(std::isinf(*ParseNumber("-inf")));
  EXPECT_FALSE(ParseNumber("0,5"));
  EXPECT_FALSE(ParseNumber(" 1"));
  EXPECT_FALSE(ParseNumber("1 "));
  EXPECT_FALSE(ParseNumber("1x"));
  EXPECT_FALSE(ParseNumber(""));
  EXPECT_FALSE(ParseNumber("box"));
}

TEST(CsvTest, FieldQuoting) {
  EXPECT_EQ(CsvField("plain"), "plain");
  EXPECT_EQ(CsvField(""), "\"\"");
  EXPECT_EQ(CsvField("a,b"), "\"a,b\"");
  EXPECT_EQ(CsvField("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(CsvField("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(CsvField(" padded"), "\" padded\"");
}

TEST(CsvTest, ParseQuotedAbsentAndLineEnds) {
  auto rows = ParseCsv("a,\"b,c\",\r\n\"\",\"x\"\"y\",\"multi\nline\"\nlast", "t.csv");
  ASSERT_TRUE(rows.ok()) << rows.status().message();
  ASSERT_EQ(rows->size(), 3u);
  ASSERT_EQ((*rows)[0].size(), 3u);
  EXPECT_EQ(*(*rows)[0][0], "a");
  EXPECT_EQ(*(*rows)[0][1], "b,c");
  EXPECT_FALSE((*rows)[0][2].has_value());  // absent cell
  EXPECT_EQ(*(*rows)[1][0], "");             // quoted empty value
  EXPECT_EQ(*(*rows)[1][1], "x\"y");
  EXPECT_EQ(*(*rows)[1][2], "multi\nline");
  EXPECT_EQ(*(*rows)[2][0], "last");
}

TEST(CsvTest, ParseErrorsNameTheLine) {
  auto unterminated = ParseCsv("a,b\n\"open,c\n", "bad.csv");
  ASSERT_FALSE(unterminated.ok());
  EXPECT_EQ(unterminated.status().message(), "bad.csv:2: unterminated quoted field");
  auto stray = ParseCsv("a,b\nc,d\"e\n", "bad.csv");
  ASSERT_FALSE(stray.ok());
  EXPECT_EQ(stray.status().message(), "bad.csv:2: quote inside an unquoted field");
  auto after = ParseCsv("\"a\"b\n", "bad.csv");
  ASSERT_FALSE(after.ok());
  EXPECT_EQ(after.status().message(), "bad.csv:1: unexpected text after a closing quote");
}

TEST(HtmlEscapeTest, EscapesMarkup) {
  EXPECT_EQ(HtmlEscape("<script>alert('x') & \"y\"</script>"),
            "&lt;script&gt;alert(&#39;x&#39;) &amp; &quot;y&quot;&lt;/script&gt;");
}

TEST(JsonForScriptTest, NoClosingTagCanAppear) {
  const nlohmann::json j = {{"name", "</script><script>alert(1)</script>"}, {"amp", "a&b"}};
  const std::string s = JsonForScript(j);
  EXPECT_EQ(s.find('<'), std::string::npos);
  EXPECT_EQ(s.find('>'), std::string::npos);
  EXPECT_EQ(s.find('&'), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(s), j);  // same value
}

TEST(PercentileTest, LinearBetweenClosestRanks) {
  EXPECT_DOUBLE_EQ(Median({3, 1, 2}), 2.0);
  EXPECT_DOUBLE_EQ(Median({4, 1, 2, 3}), 2.5);
  EXPECT_DOUBLE_EQ(Percentile({1, 2, 3, 4, 5, 6, 7, 8, 9, 10}, 90), 9.1);  // numpy.percentile
  EXPECT_TRUE(std::isnan(Median({})));
}

TEST(FlattenJsonTest, KeysInOrder) {
  const nlohmann::json j = {{"git", {{"commit", "abc"}, {"dirty", true}}}, {"seeds", {1, 2}},
                            {"argv", {{{"a", 1}}}}};
  const auto flat = FlattenJson(j);
  ASSERT_EQ(flat.size(), 4u);
  EXPECT_EQ(flat[0], (std::pair<std::string, std::string>("argv[0].a", "1")));
  EXPECT_EQ(flat[1], (std::pair<std::string, std::string>("git.commit", "abc")));
  EXPECT_EQ(flat[2], (std::pair<std::string, std::string>("git.dirty", "true")));
  EXPECT_EQ(flat[3], (std::pair<std::string, std::string>("seeds", "[1,2]")));
}

}  // namespace
}  // namespace perceptbench::reports
