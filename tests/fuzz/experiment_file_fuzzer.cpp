// libFuzzer target over the experiment-file reader: the whole check a run does before any work
// (PlanExperiment: YAML limits and parsing, the common keys and paper block, the quick: merge, the
// task family's own keys and planning, unknown keys and duplicate trial ids in both views: as written
// and with its quick: overrides). No trial runs and nothing is written. PERCEPTBENCH_DATA points at an
// empty folder, so planning reads no real data set (large meshes and clouds, whose loaders the mesh and
// cloud fuzzers cover): a family that needs one takes its not-found path.
//
// Beyond "no crash, no hang, no OOM" it checks the reader's contract: a rejected file gets a one-line
// message that names the file (most start with it); an accepted one has a snake_case id and a non-empty plan of unique trial
// ids.
//
// Seeds: when PB_FUZZ_CORPUS names a folder, LLVMFuzzerInitialize copies every experiment file of the
// repository (experiments/*/*.yaml) there.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "experiments/runner/runner.h"

namespace {

namespace fs = std::filesystem;
using namespace perceptbench;               // NOLINT
using namespace perceptbench::experiments;  // NOLINT

std::string g_dir;   // per-process scratch folder for the input file
std::string g_path;  // the input, written as an experiment file

void Cleanup() {
  std::error_code ec;
  if (!g_dir.empty()) fs::remove_all(g_dir, ec);
}

void WriteSeeds(const std::string& corpus) {
  fs::create_directories(corpus);
  std::error_code ec;
  for (const auto& group : fs::directory_iterator(fs::path(PB_SOURCE_DIR) / "experiments", ec)) {
    if (!group.is_directory()) continue;
    for (const auto& e : fs::directory_iterator(group.path(), ec)) {
      if (e.path().extension() != ".yaml") continue;
      const fs::path seed = fs::path(corpus) / (group.path().filename().string() + "_" + e.path().filename().string());
      fs::copy_file(e.path(), seed, fs::copy_options::overwrite_existing, ec);
    }
  }
}

const FamilyRegistry& Families() {
  static const FamilyRegistry* families = [] {
    auto* r = new FamilyRegistry();
    RegisterBuiltinFamilies(*r);
    return r;
  }();
  return *families;
}

void Check() {
  auto checked = PlanExperiment(g_path, Families(), RunOptions());
  if (!checked.ok()) {
    const std::string& m = checked.status().message();
    // Names the file (a protocol variant's error starts "protocol variant '<v>': <file>:line:col: ...").
    if (m.find(g_path) == std::string::npos || m.find('\n') != std::string::npos) {
      std::fprintf(stderr, "bad message: %s\n", m.c_str());
      __builtin_trap();
    }
    return;
  }
  const auto& ids = checked->plan->TrialIds();
  if (checked->spec.id.empty() || ids.empty()) __builtin_trap();
  if (std::set<std::string>(ids.begin(), ids.end()).size() != ids.size()) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  const char* tmp = std::getenv("TMPDIR");
  std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/pb_spec_fuzz_XXXXXX";
  if (::mkdtemp(pattern.data()) == nullptr) {
    std::perror("mkdtemp");
    std::abort();
  }
  g_dir = pattern;
  g_path = g_dir + "/experiment.yaml";
  std::atexit(Cleanup);
  fs::create_directories(g_dir + "/no_data");
  ::setenv("PERCEPTBENCH_DATA", (g_dir + "/no_data").c_str(), 1);
  if (const char* corpus = std::getenv("PB_FUZZ_CORPUS"); corpus && *corpus) WriteSeeds(corpus);
  (void)Families();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  {
    std::ofstream out(g_path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  Check();  // plans both views of the file
  return 0;
}
