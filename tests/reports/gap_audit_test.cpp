// The large-gap rule (reports/gap_audit.h) on hand cases, and where its outcome shows: summary.json,
// the report's published-vs-ours table and the index dashboard.
#include "reports/gap_audit.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "reports/html_writer.h"
#include "reports/json_writer.h"
#include "tests/reports/sample_report.h"

namespace perceptbench::reports {
namespace {

Comparison GapRow(std::optional<double> published, std::optional<double> ours, const std::string& unit) {
  Comparison c;
  c.quantity = "q";
  c.published = published;
  c.ours = ours;
  c.unit = unit;
  return c;
}

// A default-size report (gaps assessed) with: an unexplained large gap (83.9 vs 60 %), an explained one
// (100 vs 68 % with interval [58, 77]) and a small one (77.4 vs 70 %).
ExperimentReport GapReport(const std::string& size) {
  ExperimentReport r = testing::TinyReport();
  (*r.provenance)["run"] = {{"size", size}};
  Comparison unexplained = GapRow(83.9, 60.0, "%");
  unexplained.quantity = "CVFH N=5";
  Comparison explained = GapRow(100.0, 68.0, "%");
  explained.quantity = "CVFH N=10";
  explained.ours_low = 58.0;
  explained.ours_high = 77.0;
  explained.why_kind = "protocol";
  explained.why = "the paper checks poses by eye";
  Comparison small = GapRow(77.4, 70.0, "%");
  small.quantity = "VFH N=10";
  r.comparisons = {unexplained, explained, small};
  return r;
}

TEST(GapAuditTest, PercentWithoutIntervalIsLargePastTenPoints) {
  EXPECT_DOUBLE_EQ(*LargeGapThreshold(GapRow(80.0, 70.5, "%")), 10.0);
  EXPECT_FALSE(IsLargeGap(GapRow(80.0, 70.5, "%")));   // 9.5 points
  EXPECT_TRUE(IsLargeGap(GapRow(80.0, 69.5, "%")));    // 10.5 points
  EXPECT_TRUE(IsLargeGap(GapRow(60.0, 70.5, "%")));    // either direction
}

TEST(GapAuditTest, AFractionIsLargePastATenth) {
  EXPECT_FALSE(IsLargeGap(GapRow(0.73, 0.68, "fraction")));
  EXPECT_TRUE(IsLargeGap(GapRow(0.61, 0.47, "fraction")));
}

TEST(GapAuditTest, AnIntervalReplacesTheTenPoints) {
  Comparison c = GapRow(83.9, 67.74, "%");  // p01 Table I, CVFH N=5: 21 of 31, Wilson [50.1, 81.4]
  c.ours_low = 50.14;
  c.ours_high = 81.43;
  EXPECT_NEAR(*LargeGapThreshold(c), 31.29, 1e-9);  // twice the half-width
  EXPECT_FALSE(IsLargeGap(c));                      // 16.2 points: within our noise
  c.ours_low = 60.0;
  c.ours_high = 70.0;
  EXPECT_TRUE(IsLargeGap(c));  // the same 16.2 points past a 10-point-wide interval
}

TEST(GapAuditTest, OtherUnitsAreLargePastAQuarterOfThePaper) {
  EXPECT_DOUBLE_EQ(*LargeGapThreshold(GapRow(97.0, 120.0, "neurons")), 24.25);
  EXPECT_FALSE(IsLargeGap(GapRow(97.0, 120.0, "neurons")));
  EXPECT_TRUE(IsLargeGap(GapRow(97.0, 154.2, "neurons")));
  EXPECT_TRUE(IsLargeGap(GapRow(115.0, 6.56, "ms")));
  EXPECT_TRUE(IsLargeGap(GapRow(0.0, 0.01, "")));   // published 0: any difference
  EXPECT_FALSE(IsLargeGap(GapRow(0.0, 0.0, "")));
}

TEST(GapAuditTest, AMissingNumberIsNoGap) {
  EXPECT_FALSE(LargeGapThreshold(GapRow(std::nullopt, 5.0, "%")).has_value());
  EXPECT_FALSE(IsLargeGap(GapRow(std::nullopt, 5.0, "%")));
  EXPECT_FALSE(IsLargeGap(GapRow(63.9, std::nullopt, "%")));
}

TEST(GapAuditTest, CountsLargeGapsWithoutAWhyExceptInAQuickRun) {
  EXPECT_TRUE(IsUnexplainedGap(GapReport("default").comparisons[0]));
  EXPECT_FALSE(IsUnexplainedGap(GapReport("default").comparisons[1]));  // large, with a why
  EXPECT_EQ(CountUnexplainedGaps(GapReport("default")), 1);
  EXPECT_EQ(CountUnexplainedGaps(GapReport("full")), 1);
  EXPECT_EQ(CountUnexplainedGaps(GapReport("quick")), 0);
  EXPECT_FALSE(GapsAssessed(GapReport("quick")));
}

TEST(GapAuditTest, SummaryJsonCarriesKindLargeGapAndTheCount) {
  auto text = FormatSummaryJson(GapReport("default"), "0");
  ASSERT_TRUE(text.ok()) << text.status().message();
  const nlohmann::json j = nlohmann::json::parse(*text);
  EXPECT_EQ(j["unexplained_gaps"], 1);
  EXPECT_EQ(j["comparisons"][0]["large_gap"], true);
  EXPECT_EQ(j["comparisons"][0]["why_kind"], "");
  EXPECT_EQ(j["comparisons"][1]["large_gap"], true);
  EXPECT_EQ(j["comparisons"][1]["why_kind"], "protocol");
  EXPECT_EQ(j["comparisons"][1]["why"], "the paper checks poses by eye");
  EXPECT_EQ(j["comparisons"][1]["ours_low"], 58.0);
  EXPECT_EQ(j["comparisons"][2]["large_gap"], false);
  auto back = ParseSummaryJson(*text, "summary.json");
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ(back->comparisons[1].why_kind, "protocol");
  EXPECT_EQ(back->comparisons[1].why, "the paper checks poses by eye");
  EXPECT_DOUBLE_EQ(*back->comparisons[1].ours_high, 77.0);
  EXPECT_EQ(CountUnexplainedGaps(*back), 1);

  auto quick = FormatSummaryJson(GapReport("quick"), "0");
  ASSERT_TRUE(quick.ok());
  const nlohmann::json q = nlohmann::json::parse(*quick);
  EXPECT_TRUE(q["comparisons"][0]["large_gap"].is_null());
  EXPECT_EQ(q["unexplained_gaps"], 0);
}

TEST(GapAuditTest, ASummaryWithoutTheGapKeysStillReads) {
  auto text = FormatSummaryJson(GapReport("default"), "0");
  ASSERT_TRUE(text.ok());
  nlohmann::json j = nlohmann::json::parse(*text);
  j.erase("unexplained_gaps");
  for (auto& c : j["comparisons"]) {
    for (const char* key : {"why_kind", "why", "large_gap", "ours_low", "ours_high"}) c.erase(key);
  }
  auto back = ParseSummaryJson(j.dump(), "old_summary.json");
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ(back->comparisons[1].why_kind, "");
  EXPECT_EQ(CountUnexplainedGaps(*back), 2);  // both large gaps now lack a why
}

TEST(GapAuditTest, ThePageShowsTheWhyAndMarksTheUnexplainedGap) {
  auto html = RenderReportHtml(GapReport("default"), "0");
  ASSERT_TRUE(html.ok()) << html.status().message();
  EXPECT_NE(html->find("<th>why</th>"), std::string::npos);
  EXPECT_NE(html->find("data-gap=\"unexplained\">unexplained gap</span>"), std::string::npos);
  EXPECT_NE(html->find("data-gap=\"explained\">large gap</span> <span class=\"why-kind\" data-why=\"protocol\">"
                       "protocol</span>: the paper checks poses by eye"),
            std::string::npos);
  EXPECT_NE(html->find("<small>[58, 77] %</small>"), std::string::npos);
  const size_t first = html->find("unexplained gap</span>");
  EXPECT_EQ(html->find("unexplained gap</span>", first + 1), std::string::npos);  // the small gap is not marked

  auto quick = RenderReportHtml(GapReport("quick"), "0");
  ASSERT_TRUE(quick.ok());
  EXPECT_EQ(quick->find("data-gap="), std::string::npos);  // a quick run assesses no gap
  EXPECT_NE(quick->find("data-why=\"protocol\""), std::string::npos);  // but still says why
}

TEST(GapAuditTest, TheIndexCountsUnexplainedGapsPerExperiment) {
  ExperimentReport quick = GapReport("quick");
  quick.id = "p01_quick";
  ExperimentReport assessed = GapReport("default");
  assessed.id = "p01_table1";
  auto html = RenderIndexHtml({quick, assessed}, {}, IndexOptions{});
  ASSERT_TRUE(html.ok()) << html.status().message();
  EXPECT_NE(html->find("<th>unexplained gaps</th>"), std::string::npos);
  EXPECT_NE(html->find("<span data-unexplained-gaps=\"1\" class=\"bad\">1</span>"), std::string::npos);
  EXPECT_EQ(html->find("data-unexplained-gaps=\"0\""), std::string::npos);  // the quick row shows none
  EXPECT_NE(html->find("1 unexplained gap</span>;"), std::string::npos);
  auto only_quick = RenderIndexHtml({quick}, {}, IndexOptions{});
  ASSERT_TRUE(only_quick.ok());
  EXPECT_NE(only_quick->find("inconclusive; gaps not assessed (quick run); "), std::string::npos);
}

}  // namespace
}  // namespace perceptbench::reports
