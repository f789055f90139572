#include "reports/json_writer.h"

#include <gtest/gtest.h>

#include <clocale>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <locale>

#include <nlohmann/json.hpp>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "reports/file_io.h"
#include "reports/html_writer.h"
#include "reports/report_writer.h"
#include "tests/reports/sample_report.h"
#include "tests/reports/test_util.h"

namespace perceptbench::reports {
namespace {

using nlohmann::json;
using testing::Fingerprint;
using testing::FullReport;
using testing::TempDir;
using testing::TinyReport;

TEST(SummaryJsonTest, ContentsOfTinyReport) {
  auto text = FormatSummaryJson(TinyReport(), "deadbeef");
  ASSERT_TRUE(text.ok()) << text.status().message();
  const json j = json::parse(*text);
  EXPECT_EQ(j["schema_version"], 1);
  EXPECT_EQ(j["id"], "tiny");
  EXPECT_EQ(j["metrics"][0],
            json::parse(R"({"direction":"higher_is_better","is_timing":false,"name":"accuracy",
                            "repeats":[],"tolerance":0.01,"value":0.5})"));
  EXPECT_EQ(j["metrics"][1]["is_timing"], true);
  EXPECT_EQ(j["metrics"][1]["repeats"], json::parse("[12.34567, 1000]"));
  EXPECT_EQ(j["comparisons"][0]["difference"].get<double>(), 0.5 - 0.9);
  EXPECT_TRUE(j["comparisons"][1]["published"].is_null());
  EXPECT_TRUE(j["comparisons"][1]["difference"].is_null());
  EXPECT_EQ(j["results_csv"],
            json::parse(R"({"file":"results.csv","sha256":"deadbeef","rows":3,"ok":2,"failed":1,"skipped":0,
                            "label_columns":["class","predicted"],"value_columns":["correct","error_deg"],
                            "timing_columns":["describe","match"]})"));
  EXPECT_EQ(j["provenance"]["git"]["commit"], "abc123");
  EXPECT_EQ(j["tables"][0]["file"], "tables/table_1.csv");
  // Sorted keys, 2-space indent, final newline.
  EXPECT_EQ(text->substr(0, 18), "{\n  \"citation\": \"A");
  EXPECT_EQ(text->back(), '\n');
}

TEST(SummaryJsonTest, RoundTripOfEveryPart) {
  const ExperimentReport full = FullReport();
  auto text = FormatSummaryJson(full, "abc");
  ASSERT_TRUE(text.ok()) << text.status().message();
  ResultsCsvInfo info;
  auto back = ParseSummaryJson(*text, "summary.json", &info);
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_TRUE(back->rows.empty());
  EXPECT_EQ(info.sha256, "abc");
  EXPECT_EQ(info.rows, static_cast<int>(full.rows.size()));
  EXPECT_EQ(info.failed, 1);
  EXPECT_EQ(info.skipped, 1);
  ExperimentReport expected = full;
  back->rows = expected.rows;
  EXPECT_EQ(Fingerprint(*back), Fingerprint(expected));
  EXPECT_EQ(back->confusion_matrices[0].counts, full.confusion_matrices[0].counts);
  EXPECT_TRUE(std::isnan(back->bar_charts[1].values[3]));
  EXPECT_FALSE(back->comparisons[2].published.has_value());
  EXPECT_EQ(back->comparisons[0].metric, "accuracy");
  EXPECT_EQ(back->comparisons[1].metric, "");
}

TEST(SummaryJsonTest, TheSuiteIsWrittenWhenKnownAndOptionalOnRead) {
  ExperimentReport r = TinyReport();
  r.suite = "nightly";
  auto text = FormatSummaryJson(r, "h");
  ASSERT_TRUE(text.ok());
  EXPECT_EQ(json::parse(*text)["suite"], "nightly");
  auto back = ParseSummaryJson(*text, "s.json");
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ(back->suite, "nightly");
  r.suite.clear();  // a summary written before suites existed (the committed baselines) has no key
  auto old = FormatSummaryJson(r, "h");
  ASSERT_TRUE(old.ok());
  EXPECT_FALSE(json::parse(*old).contains("suite"));
  auto read_old = ParseSummaryJson(*old, "s.json");
  ASSERT_TRUE(read_old.ok()) << read_old.status().message();
  EXPECT_EQ(read_old->suite, "");
}

TEST(SummaryJsonTest, NonFiniteNumbersAreStrings) {
  ExperimentReport r = TinyReport();
  r.metrics[0].value = std::nan("");
  r.metrics[1].repeats = {-std::numeric_limits<double>::infinity()};
  auto text = FormatSummaryJson(r, "h");
  ASSERT_TRUE(text.ok());
  const json j = json::parse(*text);
  EXPECT_EQ(j["metrics"][0]["value"], "nan");
  EXPECT_EQ(j["metrics"][1]["repeats"][0], "-inf");
  auto back = ParseSummaryJson(*text, "s.json");
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_TRUE(std::isnan(back->metrics[0].value));
  EXPECT_TRUE(std::isinf(back->metrics[1].repeats[0]));
}

TEST(SummaryJsonTest, RejectsMalformedDocuments) {
  auto text = FormatSummaryJson(TinyReport(), "h");
  ASSERT_TRUE(text.ok());
  json j = json::parse(*text);
  {
    json k = j;
    k["surprise"] = 1;
    EXPECT_EQ(ParseSummaryJson(k.dump(), "s.json").status().message(), "s.json: $.surprise: unknown key");
  }
  {
    json k = j;
    k["metrics"][1]["direction"] = "sideways";
    EXPECT_EQ(ParseSummaryJson(k.dump(), "s.json").status().message(),
              "s.json: $.metrics[1].direction: expected higher_is_better or lower_is_better, got 'sideways'");
  }
  {
    json k = j;
    k["metrics"][0]["value"] = "0.5";
    EXPECT_EQ(ParseSummaryJson(k.dump(), "s.json").status().message(),
              "s.json: $.metrics[0].value: expected a number (or \"nan\", \"inf\", \"-inf\")");
  }
  {
    json k = j;
    k.erase("provenance");
    EXPECT_EQ(ParseSummaryJson(k.dump(), "s.json").status().message(), "s.json: $.provenance: missing");
  }
  {
    json k = j;
    k["schema_version"] = 99;
    EXPECT_FALSE(ParseSummaryJson(k.dump(), "s.json").ok());
  }
  EXPECT_EQ(ParseSummaryJson("{", "s.json").status().code(), StatusCode::kInvalidInput);
  EXPECT_EQ(ParseSummaryJson("[]", "s.json").status().message(), "s.json: $: expected an object");
}

// A number past double's range is a parse error of the file, not an exception escaping compare
// (found by tests/fuzz/run_json_fuzzer.cpp).
TEST(SummaryJsonTest, NumberOutOfRangeIsAnErrorNamingTheFile) {
  auto text = FormatSummaryJson(TinyReport(), "h");
  ASSERT_TRUE(text.ok());
  const size_t at = text->find("\"schema_version\": 1");
  ASSERT_NE(at, std::string::npos);
  std::string huge = *text;
  huge.replace(at, std::string("\"schema_version\": 1").size(), "\"schema_version\": 1e999");
  auto parsed = ParseSummaryJson(huge, "s.json");
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(parsed.status().code(), StatusCode::kInvalidInput);
  EXPECT_EQ(parsed.status().message().rfind("s.json: not valid JSON: ", 0), 0u) << parsed.status().message();
}

TEST(SummaryJsonTest, ValidationNamesTheFault) {
  ExperimentReport r = TinyReport();
  r.metrics.push_back(r.metrics[0]);
  EXPECT_EQ(FormatSummaryJson(r, "h").status().message(), "report 'tiny': duplicate metric 'accuracy'");
  r = TinyReport();
  r.confusion_matrices = {{"cm", "", {"a", "b"}, {{1, 2}}}};
  EXPECT_EQ(FormatSummaryJson(r, "h").status().message(), "report 'tiny': confusion matrix 'cm': rows != labels");
  r = TinyReport();
  r.provenance = json::array();
  EXPECT_FALSE(FormatSummaryJson(r, "h").ok());
}

TEST(ReportDirTest, WriteThenReadBack) {
  TempDir dir;
  const ExperimentReport full = FullReport();
  auto written = WriteExperimentReport(dir.str(), full);
  ASSERT_TRUE(written.ok()) << written.status().message();
  for (const char* f : {"results.csv", "summary.json", "report.html", "tables/table_2.csv"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  }
  // summary.json last (its presence marks a complete folder); no temp files left.
  EXPECT_EQ(written->files.back(), dir / "summary.json");
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir.str())) {
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
  }
  auto csv = ReadText(dir / "results.csv");
  ASSERT_TRUE(csv.ok());
  EXPECT_EQ(written->results_sha256, Sha256HexOf(*csv));
  auto html = ReadText(dir / "report.html");
  ASSERT_TRUE(html.ok());
  EXPECT_NE(html->find(written->results_sha256), std::string::npos);  // G12: report names its results

  auto back = ReadExperimentDir(dir.str());
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ(Fingerprint(*back), Fingerprint(full));

  auto tree = ReadExperimentTree(dir.str());
  ASSERT_TRUE(tree.ok());
  EXPECT_EQ(tree->size(), 1u);
}

TEST(ReportDirTest, DetectsResultsThatDoNotMatchTheSummary) {
  TempDir dir;
  ASSERT_TRUE(WriteExperimentReport(dir.str(), TinyReport()).ok());
  auto csv = ReadText(dir / "results.csv");
  ASSERT_TRUE(AtomicWriteText(dir / "results.csv", *csv + "model=extra,cvfh,ok,,,,,,,\n").ok());
  auto back = ReadExperimentDir(dir.str());
  ASSERT_FALSE(back.ok());
  EXPECT_NE(back.status().message().find("does not match summary.json"), std::string::npos)
      << back.status().message();
  ReadOptions no_rows;
  no_rows.read_rows = false;
  EXPECT_TRUE(ReadExperimentDir(dir.str(), no_rows).ok());
}

TEST(ReportDirTest, InvalidReportWritesNothing) {
  TempDir dir;
  ExperimentReport r = TinyReport();
  r.tables[0].rows.push_back({"only one cell"});
  ASSERT_FALSE(WriteExperimentReport(dir / "out", r).ok());
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

TEST(ReportDirTest, FindsExperimentSubfolders) {
  TempDir dir;
  ExperimentReport a = TinyReport(), b = TinyReport();
  b.id = "tiny_b";
  ASSERT_TRUE(WriteExperimentReport(dir / "b", b).ok());
  ASSERT_TRUE(WriteExperimentReport(dir / "a", a).ok());
  std::filesystem::create_directories(dir / "not_an_experiment");
  auto dirs = FindExperimentDirs(dir.str());
  ASSERT_TRUE(dirs.ok());
  EXPECT_EQ(*dirs, (std::vector<std::string>{dir / "a", dir / "b"}));
  EXPECT_EQ(FindExperimentDirs(dir / "nope").status().code(), StatusCode::kNotFound);
}

// A numpunct facet with a decimal comma and digit grouping, for the global C++ locale.
struct CommaNumpunct : std::numpunct<char> {
  char do_decimal_point() const override { return ','; }
  char do_thousands_sep() const override { return '.'; }
  std::string do_grouping() const override { return "\3"; }
};

// Makes de_DE.UTF-8 usable for setlocale: the system's if installed, else compiled once with localedef
// into a cache folder named by LOCPATH. Returns false when neither works.
bool UseGermanCLocale() {
  if (std::setlocale(LC_ALL, "de_DE.UTF-8")) return true;
  const auto dir = std::filesystem::temp_directory_path() / "perceptbench_test_locales";
  if (!std::filesystem::exists(dir / "de_DE.UTF-8" / "LC_NUMERIC")) {
    std::filesystem::create_directories(dir);
    const std::string cmd = "localedef -i de_DE -f UTF-8 '" + (dir / "de_DE.UTF-8").string() + "' >/dev/null 2>&1";
    if (std::system(cmd.c_str()) != 0 && !std::filesystem::exists(dir / "de_DE.UTF-8" / "LC_NUMERIC")) return false;
  }
  ::setenv("LOCPATH", dir.c_str(), 1);
  return std::setlocale(LC_ALL, "de_DE.UTF-8") != nullptr;
}

TEST(LocaleTest, OutputsIgnoreTheGlobalLocale) {
  const ExperimentReport full = FullReport();
  const std::string reference = Fingerprint(full) + *RenderReportHtml(full, "h");
  const std::locale old_cpp = std::locale::global(std::locale(std::locale::classic(), new CommaNumpunct));
  const bool german = UseGermanCLocale();
  if (german) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.1f", 0.5);
    EXPECT_STREQ(buf, "0,5");  // the C locale really changed
  }
  const std::string under_locale = Fingerprint(full) + *RenderReportHtml(full, "h");
  // Reading back must also ignore the locale.
  auto csv = FormatResultsCsv(full.rows);
  auto rows = ParseResultsCsv(*csv, "r.csv");
  auto summary = ParseSummaryJson(*FormatSummaryJson(full, "h"), "s.json");
  std::setlocale(LC_ALL, "C");
  std::locale::global(old_cpp);
  EXPECT_EQ(under_locale, reference);
  ASSERT_TRUE(rows.ok()) << rows.status().message();
  ASSERT_TRUE(summary.ok()) << summary.status().message();
  EXPECT_DOUBLE_EQ(summary->metrics[0].value, full.metrics[0].value);
  if (!german) GTEST_SKIP() << "de_DE.UTF-8 unavailable (no locale, no localedef): checked the C++ locale only";
}

}  // namespace
}  // namespace perceptbench::reports

namespace perceptbench::reports {
namespace {

// A writer killed at arbitrary moments never leaves a torn file: every visible file is a complete
// version (reliability.md G5).
TEST(ReportDirTest, KilledWriterLeavesNoTornFile) {
  TempDir dir;
  const std::string out = dir / "exp";
  ExperimentReport base = testing::FullReport();
  ASSERT_TRUE(WriteExperimentReport(out, base).ok());
  for (int trial = 0; trial < 4; ++trial) {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      ExperimentReport r = base;
      for (int i = 0;; ++i) {
        r.rows[0].values["rot_err_deg"] = i;  // every version differs
        r.stand_in_note.assign(1000 + (i % 7) * 5000, 'x');  // and has a different size
        if (!WriteExperimentReport(out, r).ok()) ::_exit(3);
      }
    }
    ::usleep(20000 + 37000 * trial);
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "writer exited on its own: " << status;
    auto csv = ReadResultsCsv(out + "/results.csv");
    ASSERT_TRUE(csv.ok()) << csv.status().message();
    EXPECT_EQ(csv->size(), base.rows.size());
    ResultsCsvInfo info;
    auto summary = ReadSummaryJson(out + "/summary.json", &info);
    ASSERT_TRUE(summary.ok()) << summary.status().message();
    auto html = ReadText(out + "/report.html");
    ASSERT_TRUE(html.ok());
    EXPECT_EQ(html->substr(html->size() - 8), "</html>\n");
    // The folder as a whole is either consistent or detectably mixed (summary.json is written last).
    auto whole = ReadExperimentDir(out);
    if (!whole.ok()) {
      EXPECT_NE(whole.status().message().find("does not match summary.json"), std::string::npos);
    }
  }
}

}  // namespace
}  // namespace perceptbench::reports
