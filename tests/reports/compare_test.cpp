#include "reports/compare.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "reports/file_io.h"
#include "reports/report_writer.h"
#include "tests/reports/sample_report.h"
#include "tests/reports/test_util.h"

namespace perceptbench::reports {
namespace {

using testing::FullReport;
using testing::TempDir;

Metric Accuracy(const std::string& name, double v, double tol, Direction d = Direction::kHigherIsBetter) {
  return {name, v, d, tol, false, {}};
}
Metric Timing(const std::string& name, std::vector<double> repeats) {
  Metric m{name, 0.0, Direction::kLowerIsBetter, 0.0, true, repeats};
  std::vector<double> s = repeats;
  std::sort(s.begin(), s.end());
  m.value = s.empty() ? 0.0 : (s.size() % 2 ? s[s.size() / 2] : 0.5 * (s[s.size() / 2 - 1] + s[s.size() / 2]));
  return m;
}
ExperimentReport With(std::vector<Metric> metrics) {
  ExperimentReport r;
  r.id = "exp";
  r.metrics = std::move(metrics);
  return r;
}
const MetricComparison& Find(const CompareResult& r, const std::string& name) {
  for (const auto& m : r.metrics) {
    if (m.name == name) return m;
  }
  ADD_FAILURE() << "no metric " << name;
  static MetricComparison none;
  return none;
}

TEST(CompareTest, AccuracyVerdictsAgainstTolerance) {
  const ExperimentReport base = With({Accuracy("acc_drop", 0.90, 0.02), Accuracy("acc_within", 0.90, 0.02),
                                      Accuracy("acc_up", 0.90, 0.02), Accuracy("err_up", 3.0, 0.5, Direction::kLowerIsBetter),
                                      Accuracy("err_down", 3.0, 0.5, Direction::kLowerIsBetter),
                                      Accuracy("exact", 0.5, 0.0), Accuracy("gone", 1.0, 0.0)});
  const ExperimentReport next = With({Accuracy("acc_drop", 0.85, 0.02), Accuracy("acc_within", 0.885, 0.02),
                                      Accuracy("acc_up", 0.95, 0.02), Accuracy("err_up", 3.6, 0.5, Direction::kLowerIsBetter),
                                      Accuracy("err_down", 2.0, 0.5, Direction::kLowerIsBetter),
                                      Accuracy("exact", 0.5 + 1e-15, 0.0), Accuracy("fresh", 1.0, 0.0)});
  const CompareResult r = Compare(base, next);
  EXPECT_EQ(Find(r, "acc_drop").verdict, Verdict::kRegressed);
  EXPECT_NEAR(*Find(r, "acc_drop").delta, -0.05, 1e-12);
  EXPECT_EQ(Find(r, "acc_within").verdict, Verdict::kOk);
  EXPECT_EQ(Find(r, "acc_up").verdict, Verdict::kImproved);
  EXPECT_EQ(Find(r, "err_up").verdict, Verdict::kRegressed);
  EXPECT_EQ(Find(r, "err_down").verdict, Verdict::kImproved);
  EXPECT_EQ(Find(r, "exact").verdict, Verdict::kOk);  // float noise is not a move
  EXPECT_EQ(Find(r, "gone").verdict, Verdict::kMissing);
  EXPECT_EQ(Find(r, "fresh").verdict, Verdict::kNew);
  EXPECT_TRUE(r.HasRegression());
  EXPECT_EQ(r.Count(Verdict::kRegressed), 2);
  EXPECT_EQ(r.metrics.back().name, "fresh");  // baseline order, then new metrics
}

TEST(CompareTest, NoRegressionWhenEqual) {
  const ExperimentReport full = FullReport();
  const CompareResult r = Compare(full, full);
  EXPECT_FALSE(r.HasRegression());
  EXPECT_EQ(r.Count(Verdict::kOk), static_cast<int>(full.metrics.size()));
  EXPECT_TRUE(r.provenance_changes.empty());
}

TEST(CompareTest, MissingMetricPolicy) {
  const ExperimentReport base = With({Accuracy("a", 1, 0), Accuracy("b", 1, 0)});
  const ExperimentReport next = With({Accuracy("a", 1, 0)});
  EXPECT_TRUE(Compare(base, next).HasRegression());
  CompareOptions lenient;
  lenient.missing_is_regression = false;
  const CompareResult r = Compare(base, next, lenient);
  EXPECT_FALSE(r.HasRegression());
  EXPECT_EQ(r.Count(Verdict::kMissing), 1);
  // New metrics never regress.
  EXPECT_FALSE(Compare(next, base).HasRegression());
}

TEST(CompareTest, NanIsARegression) {
  const CompareResult r = Compare(With({Accuracy("a", 0.9, 0.1)}), With({Accuracy("a", std::nan(""), 0.1)}));
  EXPECT_EQ(r.metrics[0].verdict, Verdict::kRegressed);
}

TEST(CompareTest, TimingsUseRatioOfMediansPastNoise) {
  const ExperimentReport base = With({Timing("slow", {10, 10, 11}), Timing("noisy", {10, 10, 11}),
                                      Timing("fast", {10, 10, 11}), Timing("tiny", {0.1, 0.1, 0.1})});
  const ExperimentReport next = With({Timing("slow", {15, 16, 15}),   // x1.5: regressed
                                      Timing("noisy", {11, 12, 12}),  // x1.2: within 1.25
                                      Timing("fast", {5, 5, 6}),      // x0.5: improved
                                      Timing("tiny", {0.3, 0.3, 0.3})});  // x3 but +0.2 ms only
  const CompareResult r = Compare(base, next);
  EXPECT_EQ(Find(r, "slow").verdict, Verdict::kRegressed);
  EXPECT_DOUBLE_EQ(*Find(r, "slow").ratio, 1.5);
  EXPECT_DOUBLE_EQ(*Find(r, "slow").base, 10.0);
  EXPECT_EQ(Find(r, "noisy").verdict, Verdict::kOk);
  EXPECT_EQ(Find(r, "fast").verdict, Verdict::kImproved);
  EXPECT_EQ(Find(r, "tiny").verdict, Verdict::kOk);
  EXPECT_FALSE(Find(r, "slow").p_value.has_value());  // 3 repeats: no U test
  CompareOptions loose;
  loose.timing_noise_ratio = 2.0;
  EXPECT_FALSE(Compare(base, next, loose).HasRegression());
  CompareOptions off;
  off.compare_timings = false;
  EXPECT_FALSE(Compare(base, next, off).HasRegression());
}

TEST(CompareTest, UTestGatesTimingsWithEnoughRepeats) {
  // Same medians ratio (x1.4) but wildly overlapping samples: not significant, so not a regression.
  const std::vector<double> base_noisy = {1, 10, 2, 20, 10, 3, 30, 10, 40};
  const std::vector<double> next_noisy = {2, 14, 1, 25, 14, 4, 28, 14, 35};
  const CompareResult overlap = Compare(With({Timing("t", base_noisy)}), With({Timing("t", next_noisy)}));
  ASSERT_TRUE(overlap.metrics[0].p_value.has_value());
  EXPECT_GT(*overlap.metrics[0].p_value, 0.05);
  EXPECT_EQ(overlap.metrics[0].verdict, Verdict::kOk);
  // Clean shift with 9 repeats each: significant.
  const std::vector<double> base_clean = {10, 10.1, 10.2, 9.9, 10, 10.1, 9.8, 10, 10.2};
  std::vector<double> next_clean;
  for (double v : base_clean) next_clean.push_back(v * 1.5);
  const CompareResult shift = Compare(With({Timing("t", base_clean)}), With({Timing("t", next_clean)}));
  EXPECT_LT(*shift.metrics[0].p_value, 0.001);
  EXPECT_EQ(shift.metrics[0].verdict, Verdict::kRegressed);
}

TEST(CompareTest, MannWhitneyMatchesReference) {
  // R: wilcox.test(1:5, 6:10, exact = FALSE, correct = TRUE) -> W = 0, p-value = 0.01219.
  EXPECT_NEAR(MannWhitneyUPValue({1, 2, 3, 4, 5}, {6, 7, 8, 9, 10}), 0.012186, 1e-5);
  // With ties, by hand: ranks of a = 1,3,3,6 -> U = 3, mu = 8, tie term 48,
  // var = 16/12 * (9 - 48/56) = 10.857, z = (5 - 0.5) / 3.295 = 1.3657, p = erfc(z / sqrt 2) = 0.1720.
  EXPECT_NEAR(MannWhitneyUPValue({1, 2, 2, 3}, {2, 3, 3, 4}), 0.17203, 1e-4);
  EXPECT_EQ(MannWhitneyUPValue({1, 1}, {1, 1}), 1.0);
  EXPECT_EQ(MannWhitneyUPValue({}, {1}), 1.0);
}

TEST(CompareTest, ProvenanceChangesAreListed) {
  ExperimentReport a = FullReport(), b = FullReport();
  (*b.provenance)["git"]["commit"] = "fedcba";
  (*b.provenance)["cpu_scaling"] = "performance";
  const CompareResult r = Compare(a, b);
  ASSERT_EQ(r.provenance_changes.size(), 2u);
  EXPECT_EQ(r.provenance_changes[0].key, "cpu_scaling");
  EXPECT_FALSE(r.provenance_changes[0].base.has_value());
  EXPECT_EQ(r.provenance_changes[1].key, "git.commit");
  EXPECT_EQ(*r.provenance_changes[1].next, "fedcba");
}

TEST(CompareTest, PlantedRegressionThroughFilesTableAndHtml) {
  TempDir dir;
  ExperimentReport base = FullReport();
  ExperimentReport next = FullReport();
  next.metrics[0].value -= 0.05;  // accuracy drop past tolerance 0.02: the planted regression
  ExperimentReport other = FullReport();
  other.id = "only_in_base";
  ASSERT_TRUE(WriteExperimentReport(dir / "base/sample_all_figures", base).ok());
  ASSERT_TRUE(WriteExperimentReport(dir / "base/only_in_base", other).ok());
  ASSERT_TRUE(WriteExperimentReport(dir / "new/sample_all_figures", next).ok());
  ReadOptions summary_only;
  summary_only.read_rows = false;
  auto b = ReadExperimentTree(dir / "base", summary_only);
  auto n = ReadExperimentTree(dir / "new", summary_only);
  ASSERT_TRUE(b.ok() && n.ok());
  const std::vector<CompareResult> results = CompareAll(*b, *n);
  ASSERT_EQ(results.size(), 2u);
  EXPECT_EQ(results[0].experiment_id, "only_in_base");
  EXPECT_EQ(results[0].Count(Verdict::kMissing), 4);
  EXPECT_EQ(results[1].Count(Verdict::kRegressed), 1);
  EXPECT_TRUE(HasRegression(results));

  const std::string table = FormatCompareTable(results);
  EXPECT_NE(table.find("compare: 1 regressed, 0 improved, 3 ok, 4 missing, 0 new\n"), std::string::npos) << table;
  // Regressions first within an experiment.
  const size_t second = table.find("\nsample_all_figures");
  EXPECT_LT(table.find("regressed", second), table.find("rotation_error_deg", second));
  EXPECT_NE(table.find("0.8333333333"), std::string::npos);

  ASSERT_TRUE(WriteCompareHtml(dir / "compare.html", results, dir / "base", dir / "new").ok());
  auto html = ReadText(dir / "compare.html");
  ASSERT_TRUE(html.ok());
  EXPECT_NE(html->find("class=\"verdict-regressed\""), std::string::npos);
  EXPECT_NE(html->find("1 metric regressed."), std::string::npos);
  EXPECT_LT(html->find("verdict-regressed"), html->find("verdict-missing"));  // regressions first

  // Without the planted change: no regression.
  auto same = CompareAll(*b, *b);
  EXPECT_FALSE(HasRegression(same));
}

TEST(CompareTest, ExperimentWithoutBaselineIsListedAndSizesAreNoted) {
  ExperimentReport base = FullReport();
  ExperimentReport next = FullReport();
  (*base.provenance)["run"]["size"] = "full";
  (*next.provenance)["run"]["size"] = "default";
  ExperimentReport unbaselined = FullReport();
  unbaselined.id = "zz_only_in_new";
  const std::vector<CompareResult> results = CompareAll({base}, {next, unbaselined});
  ASSERT_EQ(results.size(), 2u);
  EXPECT_FALSE(results[0].no_baseline);
  EXPECT_EQ(results[0].size_note, "base size full, new size default");
  EXPECT_TRUE(results[1].no_baseline);
  EXPECT_EQ(results[1].Count(Verdict::kNew), static_cast<int>(unbaselined.metrics.size()));
  EXPECT_FALSE(HasRegression(results));  // no baseline is not a regression; the CLI's exit says it
  EXPECT_EQ(ExperimentsWithoutBaseline(results), std::vector<std::string>{"zz_only_in_new"});

  const std::string table = FormatCompareTable(results);
  EXPECT_NE(table.find("NO BASELINE: 1 experiment of the new run has no baseline"), std::string::npos) << table;
  EXPECT_NE(table.find("\n  zz_only_in_new\n"), std::string::npos) << table;
  EXPECT_NE(table.find(", 1 without a baseline\n"), std::string::npos) << table;
  EXPECT_NE(table.find(base.id + ": run sizes differ (base size full, new size default)"), std::string::npos) << table;
  const std::string html = RenderCompareHtml(results, "base", "new");
  EXPECT_NE(html.find("id=\"no-baseline\""), std::string::npos);
  EXPECT_NE(html.find("<li><code>zz_only_in_new</code></li>"), std::string::npos);

  // Every experiment with a baseline: no section, the summary line as before.
  const std::string covered = FormatCompareTable(CompareAll({base}, {next}));
  EXPECT_EQ(covered.find("NO BASELINE"), std::string::npos) << covered;
  EXPECT_EQ(covered.find("without a baseline"), std::string::npos) << covered;
}

TEST(CompareOptionsTest, Validate) {
  CompareOptions o;
  EXPECT_TRUE(o.Validate().ok());
  o.timing_noise_ratio = 0.9;
  EXPECT_EQ(o.Validate().message(), "CompareOptions.timing_noise_ratio must be > 1");
}

}  // namespace
}  // namespace perceptbench::reports
