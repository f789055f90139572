// The common parts of a report that BuildReport adds to every family's aggregation: the paper's
// claims with their verdicts (paper.claims) and the paper's curves on our figures (paper.curves),
// each checked against what the experiment reports.
#include "experiments/runner/report_output.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "datasets/core/atomic_file.h"
#include "reports/json_writer.h"

namespace perceptbench::experiments {
namespace {

namespace fs = std::filesystem;

/// Reports fixed counts (Newcombe's example: 56/70 vs 48/80) and one line chart "curve".
class FixedReport final : public PlannedExperiment {
 public:
  const std::vector<std::string>& TrialIds() const override { return ids_; }
  std::vector<reports::ResultRow> RunTrial(size_t, WorkerContext&) const override { return {}; }
  Status Aggregate(const std::vector<reports::ResultRow>&, reports::ExperimentReport* report) const override {
    for (const auto& [name, value] : std::vector<std::pair<std::string, double>>{
             {"hits/a", 56}, {"n/a", 70}, {"hits/b", 48}, {"n/b", 80}, {"hits_pct/a", 80},
             {"hits_ci95_low/a", 0.69}, {"hits_ci95_high/a", 0.88}}) {
      report->metrics.push_back({name, value, reports::Direction::kHigherIsBetter, 0.0, false, {}});
    }
    report->line_charts.push_back({"curve", "ours", "x", "y", {{"ours", {1, 2}, {3, 4}}}, {}});
    (*report->provenance)["warnings"] = {"model 'mug': it looks like millimetres"};
    (*report->provenance)["git"] = "the family's";  // a runner key: the runner's value wins
    return Status::Ok();
  }

 private:
  std::vector<std::string> ids_{"t"};
};

class ReportOutputTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pb_report_output_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  Result<reports::ExperimentReport> Build(const std::string& paper_extra, const RunContext& context = RunContext{}) {
    const std::string path = (dir_ / "spec.yaml").string();
    EXPECT_TRUE(WriteFileAtomic(path, "id: fixed\ntitle: t\ntask: fixed\npaper:\n  citation: none\n" + paper_extra).ok());
    auto spec = LoadExperimentSpec(path, RunSize::kFull);
    if (!spec.ok()) return spec.status();
    return BuildReport(*spec, FixedReport(), {}, context);
  }
  fs::path dir_;
};

TEST_F(ReportOutputTest, ProvenanceGivesTheGitStateTheRunStartedFrom) {
  // The runner reads the tree's state before any work; what the tree holds when the report is written
  // (edited or committed meanwhile) is not what ran.
  RunContext context;
  context.git = {"0123abc", true};
  auto report = Build("", context);
  ASSERT_TRUE(report.ok()) << report.status().message();
  const nlohmann::json& git = (*report->provenance)["git"];
  EXPECT_EQ(git.at("commit"), "0123abc");
  EXPECT_EQ(git.at("dirty"), true);
}

TEST_F(ReportOutputTest, PaperClaimsGetTheirVerdictFromOurMetrics) {
  auto report = Build(R"(  claims:
    - {id: a_beats_b, statement: "A beats B", higher: {name: A, successes: hits/a, n: n/a}, than: {name: B, successes: hits/b, n: n/b}}
    - {id: b_beats_a, statement: "B beats A", higher: {successes: hits/b, n: n/b}, than: {successes: hits/a, n: n/a}}
)");
  ASSERT_TRUE(report.ok()) << report.status().message();
  ASSERT_EQ(report->claims.size(), 2u);
  EXPECT_EQ(report->claims[0].verdict, reports::ClaimVerdict::kConfirmed);
  EXPECT_NEAR(*report->claims[0].interval_low, 5.24, 5e-3);   // Newcombe 1998, Table II (a): 0.0524
  EXPECT_NEAR(*report->claims[0].interval_high, 33.39, 5e-3);  // and 0.3339
  EXPECT_EQ(report->claims[1].verdict, reports::ClaimVerdict::kRefuted);
  EXPECT_NE(report->claims[1].evidence.find("hits/b 48/80"), std::string::npos) << report->claims[1].evidence;
  // The claims travel through summary.json.
  auto json = reports::FormatSummaryJson(*report, std::string(64, '0'));
  ASSERT_TRUE(json.ok());
  auto back = reports::ParseSummaryJson(*json, "summary.json");
  ASSERT_TRUE(back.ok()) << back.status().message();
  ASSERT_EQ(back->claims.size(), 2u);
  EXPECT_EQ(back->claims[1].verdict, reports::ClaimVerdict::kRefuted);
  EXPECT_EQ(back->claims[0].statement, "A beats B");
}

TEST_F(ReportOutputTest, ProvenanceTheFamilySetKeepsItsWarningsBesideTheRunnersKeys) {
  auto report = Build("");
  ASSERT_TRUE(report.ok()) << report.status().message();
  const nlohmann::json& provenance = *report->provenance;
  ASSERT_TRUE(provenance.contains("warnings")) << provenance.dump();
  EXPECT_EQ(provenance["warnings"], nlohmann::json::array({"model 'mug': it looks like millimetres"}));
  EXPECT_TRUE(provenance["git"].is_object()) << provenance.dump();
  EXPECT_TRUE(provenance.contains("run"));
  auto json = reports::FormatSummaryJson(*report, std::string(64, '0'));
  ASSERT_TRUE(json.ok());
  EXPECT_NE(json->find("it looks like millimetres"), std::string::npos);
}

TEST_F(ReportOutputTest, AClaimOnAnUnreportedMetricIsAnErrorAtItsEntry) {
  auto report = Build(R"(  claims:
    - {id: typo, statement: "x", higher: {successes: hits/c, n: n/a}, than: {successes: hits/b, n: n/b}}
)");
  ASSERT_FALSE(report.ok());
  EXPECT_NE(report.status().message().find("spec.yaml:7:7"), std::string::npos) << report.status().message();
  EXPECT_NE(report.status().message().find("'hits/c' is not reported"), std::string::npos);
}

TEST_F(ReportOutputTest, ComparisonsCarryTheWhyAndTheIntervalOfTheirMetric) {
  auto report = Build(R"(  published:
    - {quantity: "A, percent", value: 95, unit: "%", metric: hits_pct/a, why: {kind: open, text: "not established"}}
    - {quantity: "A, count", value: 60, metric: hits/a}
)");
  ASSERT_TRUE(report.ok()) << report.status().message();
  ASSERT_EQ(report->comparisons.size(), 2u);
  const reports::Comparison& pct = report->comparisons[0];
  EXPECT_EQ(pct.why_kind, "open");
  EXPECT_EQ(pct.why, "not established");
  ASSERT_TRUE(pct.ours_low && pct.ours_high);  // hits_ci95_low/a and _high/a, rates x 100
  EXPECT_DOUBLE_EQ(*pct.ours_low, 69.0);
  EXPECT_DOUBLE_EQ(*pct.ours_high, 88.0);
  const reports::Comparison& count = report->comparisons[1];
  EXPECT_DOUBLE_EQ(*count.ours, 56.0);
  EXPECT_FALSE(count.ours_low.has_value());  // a count: only _pct and _rate metrics pair with an interval
}

TEST_F(ReportOutputTest, PaperCurvesAreDrawnOnTheirFigure) {
  auto report = Build(R"(  curves:
    - {name: "paper Fig. 1", figure: curve, x: [1, 2], y: [5, 6]}
)");
  ASSERT_TRUE(report.ok()) << report.status().message();
  ASSERT_EQ(report->line_charts.size(), 1u);
  ASSERT_EQ(report->line_charts[0].published.size(), 1u);
  EXPECT_EQ(report->line_charts[0].published[0].name, "paper Fig. 1");
  EXPECT_EQ(report->line_charts[0].published[0].y, (std::vector<double>{5, 6}));
  auto bad = Build(R"(  curves:
    - {name: "paper Fig. 1", figure: nope, x: [1, 2], y: [5, 6]}
)");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("figure 'nope' is not a figure of this experiment (its line charts: curve)"),
            std::string::npos)
      << bad.status().message();
}

}  // namespace
}  // namespace perceptbench::experiments
