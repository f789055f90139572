// Writes sample outputs with every figure type for the headless-browser check:
//   <dir>/sample_all_figures/{report.html,summary.json,results.csv,tables/*}   (testing::FullReport)
//   <dir>/tiny/...                                                             (testing::TinyReport)
//   <dir>/sample_quick/...        (FullReport as a quick run: greyed published-vs-ours rows)
//   <dir>/sample_head_to_head/... (testing::HeadToHeadReport: method x metric tables, paired tests)
//   <dir>/sample_trajectories/... (testing::TrajectoryReport: top-down plot, error over time, PR curve)
//   <dir>/index.html  (both, with a three-night history chart)
//   <dir>/compare.html (a planted regression)
// Usage: write_sample_report DIR      |   write_sample_report --skip MESSAGE  (prints, exits 77)
#include <cstdio>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>

#include <nlohmann/json.hpp>

#include "reports/compare.h"
#include "reports/history.h"
#include "reports/html_writer.h"
#include "reports/report_writer.h"
#include "tests/reports/sample_report.h"

using namespace perceptbench::reports;  // NOLINT: a small tool

int main(int argc, char** argv) {
  if (argc == 3 && std::strcmp(argv[1], "--skip") == 0) {
    std::printf("SKIPPED: %s\n", argv[2]);
    return 77;
  }
  if (argc != 2) {
    std::fprintf(stderr, "usage: write_sample_report DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  const ExperimentReport full = testing::FullReport();
  const ExperimentReport tiny = testing::TinyReport();
  ExperimentReport quick = testing::FullReport();
  quick.id = "sample_quick";
  (*quick.provenance)["run"]["size"] = "quick";
  const ExperimentReport head_to_head = testing::HeadToHeadReport();
  const ExperimentReport trajectories = testing::TrajectoryReport();
  for (const ExperimentReport* r :
       {&full, &tiny, static_cast<const ExperimentReport*>(&quick), &head_to_head, &trajectories}) {
    auto w = WriteExperimentReport(dir + "/" + r->id, *r);
    if (!w.ok()) {
      std::fprintf(stderr, "%s\n", w.status().message().c_str());
      return 1;
    }
  }
  std::vector<HistoryRow> history;
  for (int night = 0; night < 3; ++night) {
    ExperimentReport f = full, t = tiny;
    f.metrics[0].value -= 0.01 * night;
    t.metrics[0].value += 0.02 * night;
    auto rows = HistoryRowsFromReports({f, t}, "2026-01-0" + std::to_string(night + 1), "commit" + std::to_string(night));
    history.insert(history.end(), rows.begin(), rows.end());
  }
  perceptbench::Status s = WriteIndexHtml(dir, {full, tiny, quick}, history);
  if (!s.ok()) {
    std::fprintf(stderr, "%s\n", s.message().c_str());
    return 1;
  }
  ExperimentReport regressed = full;
  regressed.metrics[0].value -= 0.05;
  (*regressed.provenance)["git"]["commit"] = "fedcba9876543210";
  const auto results = CompareAll({full, tiny}, {regressed});
  s = WriteCompareHtml(dir + "/compare.html", results, "baseline", "new");
  if (!s.ok()) {
    std::fprintf(stderr, "%s\n", s.message().c_str());
    return 1;
  }
  std::printf("%s", FormatCompareTable(results).c_str());
  std::printf("wrote %s/sample_all_figures/report.html, %s/index.html, %s/compare.html\n", dir.c_str(), dir.c_str(),
              dir.c_str());
  return 0;
}
