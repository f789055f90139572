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

}  // namespace perceptbench::reports::testing
