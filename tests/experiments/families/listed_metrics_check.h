// The check behind PlannedExperiment::MetricNames, shared by the family conformance suite and the
// families' own tests of modes it does not plan: every metric the report holds is a listed one.
#pragma once

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "experiments/runner/task_family.h"

namespace perceptbench::test_util {

/// Runs every trial of `plan` on one WorkerContext, aggregates, and expects a non-empty report whose
/// every metric is in `listed`.
inline void ExpectListedMetricsCoverTheReport(const experiments::PlannedExperiment& plan,
                                              const std::vector<std::string>& listed) {
  const std::set<std::string> names(listed.begin(), listed.end());
  std::vector<reports::ResultRow> rows;
  experiments::WorkerContext context(0);
  for (size_t i = 0; i < plan.TrialIds().size(); ++i) {
    for (auto& row : plan.RunTrial(i, context)) rows.push_back(std::move(row));
  }
  reports::ExperimentReport report;
  ASSERT_TRUE(plan.Aggregate(rows, &report).ok());
  ASSERT_FALSE(report.metrics.empty());
  for (const auto& m : report.metrics) EXPECT_TRUE(names.count(m.name)) << m.name << " is reported but not listed";
}

}  // namespace perceptbench::test_util
