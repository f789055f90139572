// Fixed report fixtures shared by reports_test and write_sample_report.
#pragma once

#include "reports/result_model.h"

namespace perceptbench::reports::testing {

/// A tiny fixed report whose CSV/JSON text the tests compare exactly: 3 rows (one failed), two
/// methods, labels, values with awkward numbers, timings, one table, provenance.
ExperimentReport TinyReport();

/// A report with every figure type (confusion matrix, line chart with a dashed paper curve, timing
/// bars with whiskers, comparisons in two units), failures, and hostile strings (a <script> in a
/// method name, quotes, commas, non-ASCII) for the HTML and browser checks.
ExperimentReport FullReport();

/// FullReport as a head-to-head of cvfh, our_cvfh and vfh: p01-style per-method metrics
/// ("recognition_rate/<method>", "recognition_ci95_low/<method>", "recognize_ms/<method>", two
/// conditions "@sigma_mm=<s>") for the method x metric tables, and a HeadToHead with per-class rows and
/// paired tests (hand-made numbers, awkward precision).
ExperimentReport HeadToHeadReport();

/// TinyReport with the sequence figures (issue 14): a top-down plot of ground truth and estimate over
/// two room outlines, translation error over time and a place-recognition precision-recall curve.
ExperimentReport TrajectoryReport();
}  // namespace perceptbench::reports::testing
