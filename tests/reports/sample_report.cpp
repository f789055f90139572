#include "tests/reports/sample_report.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "reports/html_writer.h"

namespace perceptbench::reports::testing {

ExperimentReport TinyReport() {
  ExperimentReport r;
  r.id = "tiny";
  r.title = "Tiny report";
  r.citation = "A. Author, \"A paper\", 2011";
  r.source = "Table I";
  r.task_family = "classification";
  r.stand_in_note = "Rendered boxes instead of scanned mugs.";
  ResultRow a;
  a.trial_id = "model=box/view=0";
  a.method = "cvfh";
  a.labels = {{"class", "box"}, {"predicted", "box"}};
  a.values = {{"correct", 1.0}, {"error_deg", 0.1 + 0.2}};  // 0.30000000000000004 prints as 0.3
  a.timings_ms = {{"describe", 12.34567}, {"match", 0.5}};
  ResultRow b;
  b.trial_id = "model=box/view=1";
  b.method = "cvfh";
  b.labels = {{"class", "box"}, {"predicted", "mug, tall"}};  // comma: quoted
  b.values = {{"correct", 0.0}, {"error_deg", 1e-7}};
  b.timings_ms = {{"describe", 1000.0}};
  ResultRow c;
  c.trial_id = "model=box/view=1";
  c.method = "vfh";
  c.status = RowStatus::kFailed;
  c.message = "empty cloud: \"0 points\"";
  c.labels = {{"class", "box"}};
  c.values = {{"error_deg", std::nan("")}};
  r.rows = {a, b, c};
  r.metrics = {{"accuracy", 0.5, Direction::kHigherIsBetter, 0.01, false, {}},
               {"time_ms/describe", 506.172835, Direction::kLowerIsBetter, 0.0, true, {12.34567, 1000.0}}};
  r.comparisons = {{"Table I, accuracy", 0.9, 0.5, "", "stand-in data"},
                   {"Table I, recall", std::nullopt, 0.25, "", ""}};
  r.tables = {{"table_1", "Table I", {"method", "accuracy"}, {{"cvfh", "0.5"}, {"vfh", ""}}}};
  *r.provenance = {{"git", {{"commit", "abc123"}, {"dirty", false}}}, {"seed", 7}, {"run", {{"quick", true}}}};
  return r;
}

namespace {

// A confirmed, a refuted and an inconclusive claim (numbers with more digits than a page shows).
std::vector<Claim> SampleClaims() {
  return {{"cvfh_beats_vfh", "Sec. V: CVFH recognises more objects than VFH (26 vs 21 of 31)",
               ClaimVerdict::kConfirmed, "CVFH 26/31 vs VFH 21/31: +16.1 points", 16.129032258, 1.2345678,
               30.1234567, "points"},
              {"esf_beats_cvfh", "Sec. V: ESF recognises more objects than CVFH", ClaimVerdict::kRefuted,
               "ESF 6/31 vs CVFH 26/31: -64.5 points", -64.516129032, -78.0123456, -44.4444444, "points"},
              {"mug_handle", "Sec. VI: the handle decides the mug's pose", ClaimVerdict::kInconclusive,
               "metric 'handle_hits' missing (failed rows)", std::nullopt, std::nullopt, std::nullopt, ""}};
}

}  // namespace

ExperimentReport FullReport() {
  ExperimentReport r;
  r.id = "sample_all_figures";
  r.title = "Sample report with every figure <type> & \"quotes\"";
  r.citation = "Aldoma et al., CAD-model recognition and 6DOF pose estimation, 2011";
  r.source = "Table II, Fig. 5";
  r.task_family = "recognition";
  r.stand_in_note = "Stand-in: procedural CAD primitives rendered by OSMesa with a Kinect noise model; the "
                    "paper used 3D-Net scans. Müller's <b>note</b> must stay text.";
  const std::vector<std::string> classes = {"box", "cylinder", "sphere", "mug"};
  const std::vector<std::string> methods = {"cvfh", "our_cvfh", "<script>alert(1)</script>"};
  for (int v = 0; v < 6; ++v) {
    for (const std::string& m : methods) {
      ResultRow row;
      row.trial_id = "model=" + classes[v % 4] + "/view=" + std::to_string(v);
      row.method = m;
      row.labels = {{"class", classes[v % 4]}, {"predicted", classes[(v + (m == "cvfh")) % 4]}};
      row.values = {{"correct", (v + (m == "cvfh")) % 4 == v % 4 ? 1.0 : 0.0}, {"rot_err_deg", 1.5 * v}};
      row.timings_ms = {{"describe", 3.0 + v}, {"match", 0.25 * v}};
      if (v == 5 && m == "our_cvfh") {
        row.status = RowStatus::kFailed;
        row.message = "PCL returned an empty descriptor <for> \"view 5\"";
        row.values.clear();
      }
      if (v == 4 && m == "cvfh") {
        row.status = RowStatus::kSkipped;
        row.message = "view has no visible points";
      }
      r.rows.push_back(row);
    }
  }
  r.metrics = {{"accuracy", 0.8333333333, Direction::kHigherIsBetter, 0.02, false, {}},
               {"rotation_error_deg", 3.75, Direction::kLowerIsBetter, 0.5, false, {}},
               {"time_ms/describe", 5.75, Direction::kLowerIsBetter, 0.0, true, {5.0, 5.5, 6.0, 9.0}},
               {"time_ms/match", 0.6, Direction::kLowerIsBetter, 0.0, true, {0.5, 0.6, 0.7}}};
  r.comparisons = {{"Table II, box, recognition rate", 95.0, 91.5, "%", "fewer views than the paper", "accuracy"},
                   {"Table II, mug, recognition rate", 88.0, 90.0, "%", ""},
                   {"Table II, sphere <odd>", std::nullopt, 50.0, "%", "paper gives no number"},
                   {"Table II, mean rotation error", 4.0, 3.75, "deg", ""},
                   {"Table II, not measured", 12.0, std::nullopt, "deg", "needs real data"}};
  r.tables = {{"table_2", "Table II: recognition rate (%)", {"method", "box", "mug"},
               {{"cvfh", "91.5", "90"}, {"our_cvfh", "93", "92.5"}, {"<script>x</script>", "1", "2"}}}};
  ConfusionMatrixFigure cm;
  cm.id = "confusion_cvfh";
  cm.title = "Confusion matrix, CVFH";
  cm.labels = classes;
  cm.counts = {{5, 1, 0, 0}, {0, 6, 0, 0}, {1, 0, 4, 1}, {0, 0, 2, 4}};
  r.confusion_matrices = {cm};
  LineChartFigure lc;
  lc.id = "recall_vs_noise";
  lc.title = "Recognition rate vs noise";
  lc.x_label = "noise sigma (mm)";
  lc.y_label = "recognition rate (%)";
  lc.series = {{"cvfh", {0, 1, 2, 3}, {95, 90, 80, 60}}, {"our_cvfh", {0, 1, 2, 3}, {96, 93, 85, 70}}};
  lc.published = {{"cvfh", {0, 1.5, 3}, {97, 88, 65}}};
  r.line_charts = {lc};
  r.bar_charts = {MakeTimingBarChart(r.metrics)};
  BarChartFigure plain;
  plain.id = "views_per_class";
  plain.title = "Views per class (no whiskers)";
  plain.value_label = "views";
  plain.labels = classes;
  plain.values = {6, 6, 6, std::nan("")};
  r.bar_charts.push_back(plain);
  *r.provenance = {{"git", {{"commit", "0123456789abcdef"}, {"dirty", true}}},
                  {"build", {{"type", "Release"}, {"compiler", "GNU 12.2.0"}}},
                  {"libraries", {{"pcl", "1.13.0"}, {"opencv", "4.6.0"}}},
                  {"gl_renderer", "llvmpipe (LLVM 15.0.6, 256 bits)"},
                  {"cpu", "test CPU <model>"},
                  {"threads", 2},
                  {"seeds", {7, 8}},
                  {"config_hash", "feedbeef"},
                  {"command_line", {"perceptbench", "run", "sample"}},
                  {"run", {{"size", "default"}, {"started_utc", "2026-01-01T10:00:00Z"},
                           {"finished_utc", "2026-01-01T10:02:05Z"}, {"peak_memory_mib", 413.12890625}}},
                  {"warnings", {"Debug build <test>: timings are not representative"}}};
  r.claims = SampleClaims();
  return r;
}

namespace {

// Per-method metrics of one condition ("" or "@sigma_mm=2"), numbers with more digits than a person reads.
void AddMethodMetrics(const std::string& condition, double shift, ExperimentReport* r) {
  const std::vector<std::string> methods = {"cvfh", "our_cvfh", "vfh"};
  for (size_t i = 0; i < methods.size(); ++i) {
    const std::string key = methods[i] + condition;
    const double rate = 0.8387096774 - 0.0967741935 * static_cast<double>(i) - shift;
    r->metrics.push_back({"recognition_rate/" + key, rate, Direction::kHigherIsBetter, 0.0, false, {}});
    r->metrics.push_back({"recognition_ci95_low/" + key, rate - 0.1651234567, Direction::kHigherIsBetter, 0.0, false, {}});
    r->metrics.push_back({"recognition_ci95_high/" + key, rate + 0.0904321987, Direction::kHigherIsBetter, 0.0, false, {}});
    r->metrics.push_back({"median_rot_err_deg/" + key, 2.3456789 + static_cast<double>(i), Direction::kLowerIsBetter,
                          0.0, false, {}});
    r->metrics.push_back({"recognize_ms/" + key, 12.306267 * static_cast<double>(i + 1), Direction::kLowerIsBetter,
                          0.0, true, {12.1, 12.306267, 13.9}});
  }
}

}  // namespace

ExperimentReport HeadToHeadReport() {
  ExperimentReport r = FullReport();
  r.id = "sample_head_to_head";
  r.title = "Sample head-to-head: CVFH vs our CVFH vs VFH";
  r.metrics.clear();
  AddMethodMetrics("", 0.0, &r);
  AddMethodMetrics("@sigma_mm=2", 0.1234567, &r);
  r.metrics.push_back({"scenes_scored", 8, Direction::kHigherIsBetter, 0.0, false, {}});
  r.bar_charts = {MakeTimingBarChart(r.metrics)};
  HeadToHead h;
  h.methods = {"cvfh", "our_cvfh", "vfh"};
  h.correct_field = "correct";
  h.error_fields = {"rot_err_deg"};
  h.error_units = {"deg"};
  h.class_field = "class";
  h.trials = 31;
  h.quantities = {"accuracy", "median rot_err_deg"};
  h.quantity_units = {"", "deg"};
  for (size_t i = 0; i < h.methods.size(); ++i) {
    const double acc = (26.0 - 2.0 * static_cast<double>(i)) / 31.0;
    h.summary.push_back({h.methods[i], 31, acc, acc - 0.1651234567, acc + 0.0904321987, {1.23456789 * (i + 1)}});
  }
  for (const char* label : {"box", "cylinder", "mug"}) {
    h.classes.push_back({label, 10, {{0.9, 0.8333333333, 0.7}, {1.111111111, 2.2345678, std::nullopt}}});
  }
  h.tests = {{"correct", "cvfh", "our_cvfh", "McNemar exact", 31, 6, 4, 0.0645161290, "", 0.7539062500, 1.0, ""},
             {"correct", "cvfh", "vfh", "McNemar exact", 31, 10, 2, 0.2580645161, "", 0.0385742188, 0.1157226563, ""},
             {"correct", "our_cvfh", "vfh", "McNemar exact", 31, 7, 5, 0.0645161290, "", 0.7744140625, 1.0, ""},
             {"rot_err_deg", "cvfh", "our_cvfh", "Wilcoxon signed-rank exact", 9, 5, 40, -1.23456789, "deg",
              0.0390625, 0.1171875, ""},
             {"rot_err_deg", "cvfh", "vfh", "Wilcoxon signed-rank normal approx.", 60, 870.5, 959.5, -2.469135,
              "deg", 0.00012345678, 0.00037037034, "cvfh"},
             {"rot_err_deg", "our_cvfh", "vfh", "Wilcoxon signed-rank exact", 12, 30, 48, -1.23456789, "deg",
              0.4697265625, 0.4697265625, ""}};
  r.head_to_head = h;
  return r;
}

ExperimentReport TrajectoryReport() {
  ExperimentReport r = TinyReport();
  r.id = "sample_trajectories";
  r.title = "Sequence figures";
  TrajectoryPlotFigure plot;
  plot.id = "trajectory_top_down";
  plot.title = "Ground truth vs estimate, floor 0";
  plot.floor_plan = {{"f0_corridor_0", {0, 8, 8, 0}, {0, 0, 2, 2}}, {"f0_office_1", {0, 4, 4, 0}, {2, 2, 6, 6}}};
  plot.paths = {{"ground truth", {1, 4, 7, 7, 2, 2}, {1, 1, 1, 1.5, 1.5, 4}},
                {"estimate", {1.1, 4.2, 7.1, 6.8, 2.2, 2.1}, {0.9, 1.2, 1.1, 1.6, 1.4, std::nan("")}}};
  r.trajectory_plots = {plot};
  LineChartFigure error;
  error.id = "error_over_time";
  error.title = "Translation error over time";
  error.x_label = "time (s)";
  error.y_label = "error (m)";
  error.series = {{"mcl", {0, 1, 2, 3, 4}, {3.0, 0.2, 1.0, 0.3, 0.1}}};
  LineChartFigure pr;
  pr.id = "place_recognition_pr";
  pr.title = "Place recognition: precision vs recall (2 m)";
  pr.x_label = "recall";
  pr.y_label = "precision";
  pr.series = {{"nearest_descriptor", {0.25, 0.25, 0.5, 0.5}, {1.0, 0.5, 2.0 / 3.0, 0.5}}};
  r.line_charts = {error, pr};
  return r;
}

}  // namespace perceptbench::reports::testing
