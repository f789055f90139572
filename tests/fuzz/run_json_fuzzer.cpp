// libFuzzer target over the JSON files of a run folder that other commands read back: summary.json
// (compare, index), trials/*.json (--resume, merge) and run.json (merge). Every input goes through
// all three parsers (ParseSummaryJson, RowsFromJson, ParseRunManifest), as a user's folder may hold
// any file under any of these names.
//
// Beyond "no crash, no hang, no OOM" it checks the readers' contract: an error is one line starting
// with the file name; a parsed trial or manifest writes back to text that parses to the same text
// again (a stored trial resumes to the same rows); comparing a parsed summary with itself reports no
// regression (compare's verdict depends only on the two values).
//
// Seeds: when PB_FUZZ_CORPUS names a folder, LLVMFuzzerInitialize copies tests/fuzz/seeds/run_json (the
// files of real quick runs) there and adds the summary.json and trial file of the reports tests'
// sample reports and a manifest.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "experiments/runner/run_manifest.h"
#include "experiments/runner/trial_store.h"
#include "reports/compare.h"
#include "reports/json_writer.h"
#include "tests/reports/sample_report.h"

namespace {

namespace fs = std::filesystem;
using namespace perceptbench;               // NOLINT
using namespace perceptbench::experiments;  // NOLINT

constexpr const char* kSource = "out/e/shard_0_of_1/f.json";

// An error message is one line naming the file.
void CheckMessage(const Status& s) {
  if (s.message().rfind(kSource, 0) != 0 || s.message().find('\n') != std::string::npos) __builtin_trap();
}

void WriteSeed(const std::string& corpus, const std::string& name, const std::string& text) {
  std::ofstream(corpus + "/" + name, std::ios::binary) << text;
}

void WriteSeeds(const std::string& corpus) {
  fs::create_directories(corpus);
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(fs::path(PB_SOURCE_DIR) / "tests/fuzz/seeds/run_json", ec)) {
    fs::copy_file(e.path(), fs::path(corpus) / e.path().filename(), fs::copy_options::overwrite_existing, ec);
  }
  int n = 0;
  for (const reports::ExperimentReport& r : {reports::testing::TinyReport(), reports::testing::FullReport()}) {
    const std::string tag = std::to_string(n++);
    auto summary = reports::FormatSummaryJson(r, std::string(64, 'a'));
    if (summary.ok()) WriteSeed(corpus, "summary_" + tag + ".json", *summary);
    WriteSeed(corpus, "trial_" + tag + ".json", RowsToJson({r.rows.empty() ? "t" : r.rows[0].trial_id, "ab12", r.rows}));
  }
  RunManifest m;
  m.id = "sanity_render_roundtrip";
  m.spec_file = "/repo/experiments/sanity/render_roundtrip.yaml";
  m.config_hash = "ab12";
  m.git_commit = "c68d053";
  m.shard_count = 2;
  m.trial_ids = {"model=box_0", "model=can_0"};
  WriteSeed(corpus, "run.json", RunManifestJson(m));
}

void CheckSummary(const std::string& text) {
  auto report = reports::ParseSummaryJson(text, kSource);
  if (!report.ok()) return CheckMessage(report.status());
  const std::vector<reports::ExperimentReport> both = {*report};
  const auto results = reports::CompareAll(both, both);
  if (reports::HasRegression(results)) __builtin_trap();  // a run never regresses against itself
  (void)reports::FormatCompareTable(results);
}

void CheckTrial(const std::string& text) {
  auto trial = RowsFromJson(text, kSource);
  if (!trial.ok()) return CheckMessage(trial.status());
  const std::string written = RowsToJson(*trial);
  auto again = RowsFromJson(written, kSource);
  if (!again.ok() || RowsToJson(*again) != written) __builtin_trap();
}

void CheckManifest(const std::string& text) {
  auto manifest = ParseRunManifest(text, kSource);
  if (!manifest.ok()) return CheckMessage(manifest.status());
  const std::string written = RunManifestJson(*manifest);
  auto again = ParseRunManifest(written, kSource);
  if (!again.ok() || RunManifestJson(*again) != written) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  if (const char* corpus = std::getenv("PB_FUZZ_CORPUS"); corpus && *corpus) WriteSeeds(corpus);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  CheckSummary(text);
  CheckTrial(text);
  CheckManifest(text);
  return 0;
}
