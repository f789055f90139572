// Runner mechanics on a small real family ("seeded_draws"): determinism across threads and shards,
// shard+merge equality, merge refusals, resume after a kill, failure rows and spec rejection, and
// per-trial artifacts through all of them.
#include "experiments/runner/runner.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <random>
#include <thread>

#include "datasets/core/atomic_file.h"
#include "datasets/core/rng.h"
#include "experiments/families/kit/row_schema.h"
#include "experiments/runner/artifact_store.h"
#include "experiments/runner/trial_store.h"
#include "reports/report_writer.h"

namespace perceptbench::experiments {
namespace {

namespace fs = std::filesystem;
using reports::ResultRow;

// The rows of SeededDraws, with its artifact column.
struct DrawRows {
  kit::RowSchema schema;
  kit::LabelField parity = schema.Label("parity", "even or odd trial index");
  kit::LabelField draws_file = schema.Artifact("draws_file", "the three draws as text");
  kit::ValueField a = schema.Value("a", "", "draw"), b = schema.Value("b", "", "draw"), c = schema.Value("c", "", "draw");
};
const DrawRows& Draws() {
  static const DrawRows kRows;
  return kRows;
}

// The stop flag a test hands the runner (RunOptions::stop), and the trial that sets it, as a signal
// arriving during that trial would (none when empty).
std::atomic<bool> g_stop_flag{false};
std::string g_stop_in_trial;

// Each trial draws three numbers from its own seeded stream; trials named in fail_trials fail. With
// `artifacts`, each trial also writes its draws as the artifact "draws.txt". The trial g_stop_in_trial
// requests a stop (g_stop_flag), sees it through WorkerContext::stop() and gives up, as a long training
// does.
class SeededDraws final : public PlannedExperiment {
 public:
  // Trial ids are "draw=<i>" for i < trials, or "draw=<name>" for each of `names` when given.
  SeededDraws(const ExperimentSpec& spec, int trials, std::vector<std::string> fail, int sleep_ms,
              const std::vector<std::string>& names, bool artifacts)
      : spec_(spec), fail_(std::move(fail)), sleep_ms_(sleep_ms), artifacts_(artifacts) {
    for (int i = 0; i < trials && names.empty(); ++i) ids_.push_back("draw=" + std::to_string(i));
    for (const auto& name : names) ids_.push_back("draw=" + name);
  }
  const std::vector<std::string>& TrialIds() const override { return ids_; }
  std::vector<ResultRow> RunTrial(size_t index, WorkerContext& context) const override {
    if (sleep_ms_ > 0) std::this_thread::sleep_for(std::chrono::milliseconds(sleep_ms_));
    ResultRow row;
    row.trial_id = ids_[index];
    row.method = "uniform";
    if (ids_[index] == g_stop_in_trial) {
      g_stop_flag = true;
      EXPECT_TRUE(context.stop().stop_requested());
      row.status = reports::RowStatus::kFailed;
      row.message = context.stop().Check("drawing").message();
      return {row};
    }
    if (std::find(fail_.begin(), fail_.end(), ids_[index]) != fail_.end()) {
      row.status = reports::RowStatus::kFailed;
      row.message = "planted failure";
      return {row};
    }
    Rng rng(StreamSeed(spec_.seed, ids_[index], "draws"));
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (const char* k : {"a", "b", "c"}) row.values[k] = u(rng);
    row.labels["parity"] = index % 2 ? "odd" : "even";
    if (artifacts_) {
      const std::string text = std::to_string(row.values["a"]) + " " + std::to_string(row.values["b"]) + " " +
                               std::to_string(row.values["c"]) + "\n";
      auto path = context.WriteArtifact("draws.txt", text);
      EXPECT_TRUE(path.ok()) << path.status().message();
      Draws().draws_file.Set(&row, path.ok() ? *path : "");
    }
    return {row};
  }
  const kit::RowSchema* RowFields() const override { return &Draws().schema; }
  Status Aggregate(const std::vector<ResultRow>& rows, reports::ExperimentReport* report) const override {
    double sum = 0;
    int n = 0;
    for (const auto& r : rows) {
      if (r.status != reports::RowStatus::kOk) continue;
      sum += r.values.at("a");
      ++n;
    }
    reports::Metric m;
    m.name = "mean_a";
    m.value = n ? sum / n : 0;
    report->metrics.push_back(m);
    return Status::Ok();
  }

 private:
  ExperimentSpec spec_;
  std::vector<std::string> ids_, fail_;
  int sleep_ms_;
  bool artifacts_;
};

FamilyRegistry TestFamilies() {
  FamilyRegistry r;
  r.Add("seeded_draws", "test family", [](const ExperimentSpec& spec, const FamilyContext&) -> Result<std::unique_ptr<PlannedExperiment>> {
    int trials = 10, sleep_ms = 0;
    bool artifacts = false;
    std::vector<std::string> fail, names;
    PB_RETURN_IF_ERROR(spec.root.Read("trials", &trials, 1, 100000));
    PB_RETURN_IF_ERROR(spec.root.Read("fail_trials", &fail));
    PB_RETURN_IF_ERROR(spec.root.Read("sleep_ms", &sleep_ms, 0, 1000));
    PB_RETURN_IF_ERROR(spec.root.Read("names", &names));
    PB_RETURN_IF_ERROR(spec.root.Read("artifacts", &artifacts));
    return std::unique_ptr<PlannedExperiment>(new SeededDraws(spec, trials, fail, sleep_ms, names, artifacts));
  });
  return r;
}

class RunnerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pb_runner_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Spec(const std::string& extra, const std::string& name = "exp.yaml") {
    const std::string path = (dir_ / name).string();
    EXPECT_TRUE(WriteFileAtomic(path, "id: draws\ntitle: Draws\ntask: seeded_draws\npaper: {citation: none}\n"
                                      "seed: 3\ntrials: 23\n" + extra).ok());
    return path;
  }
  RunOptions Options(const std::string& out, int threads = 1) {
    RunOptions o;
    o.out_root = (dir_ / out).string();
    o.threads = threads;
    o.progress = Progress::Mode::kQuiet;
    return o;
  }
  std::string Results(const std::string& out) {
    return ReadFile((dir_ / out / "draws" / "results.csv").string()).value();
  }
  // Every file under <out>/draws/artifacts (relative path -> contents).
  std::map<std::string, std::string> Artifacts(const std::string& out) {
    std::map<std::string, std::string> files;
    const fs::path root = dir_ / out / "draws" / "artifacts";
    if (!fs::exists(root)) return files;
    for (const auto& e : fs::recursive_directory_iterator(root)) {
      if (e.is_regular_file()) files[fs::relative(e.path(), root).string()] = ReadFile(e.path().string()).value();
    }
    return files;
  }

  fs::path dir_;
  FamilyRegistry families_ = TestFamilies();
};

TEST_F(RunnerTest, SameSeedSameResultsForOneOrManyThreads) {
  const std::string spec = Spec("");
  ASSERT_TRUE(RunExperiment(spec, families_, Options("t1", 1)).ok());
  ASSERT_TRUE(RunExperiment(spec, families_, Options("t3", 3)).ok());
  EXPECT_EQ(Results("t1"), Results("t3"));
  EXPECT_NE(Results("t1").find("draw=22"), std::string::npos);
}

TEST_F(RunnerTest, DifferentSeedChangesResults) {
  const std::string spec = Spec("");
  ASSERT_TRUE(RunExperiment(spec, families_, Options("s3")).ok());
  RunOptions o = Options("s4");
  o.seed = 4;
  ASSERT_TRUE(RunExperiment(spec, families_, o).ok());
  EXPECT_NE(Results("s3"), Results("s4"));
}

TEST_F(RunnerTest, ShardsMergeIntoExactlyTheUnshardedResults) {
  const std::string spec = Spec("");
  ASSERT_TRUE(RunExperiment(spec, families_, Options("whole")).ok());
  for (int i = 0; i < 3; ++i) {
    RunOptions o = Options("parts", 2);
    o.shard = {i, 3};
    auto outcome = RunExperiment(spec, families_, o);
    ASSERT_TRUE(outcome.ok()) << outcome.status().message();
    EXPECT_FALSE(outcome->report_written);
    EXPECT_EQ(outcome->planned, i < 2 ? 8u : 7u);  // 23 trials: 8 + 8 + 7
  }
  auto merged = MergeShards({(dir_ / "parts").string()}, families_, (dir_ / "merged").string(), "test");
  ASSERT_TRUE(merged.ok()) << merged.status().message();
  ASSERT_EQ(merged->size(), 1u);
  EXPECT_EQ(Results("whole"), Results("merged"));
}

TEST_F(RunnerTest, MergeRefusesMissingDuplicateAndMismatchedShards) {
  const std::string spec = Spec("");
  for (int i : {0, 2}) {
    RunOptions o = Options("a");
    o.shard = {i, 3};
    ASSERT_TRUE(RunExperiment(spec, families_, o).ok());
  }
  auto missing = MergeShards({(dir_ / "a").string()}, families_, (dir_ / "m").string(), "");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.status().message(), "merge: draws: shard 1/3 is missing");

  // The same shard from two output roots.
  RunOptions dup = Options("b");
  dup.shard = {2, 3};
  ASSERT_TRUE(RunExperiment(spec, families_, dup).ok());
  RunOptions one = Options("b");
  one.shard = {1, 3};
  ASSERT_TRUE(RunExperiment(spec, families_, one).ok());
  auto twice = MergeShards({(dir_ / "a").string(), (dir_ / "b").string()}, families_, (dir_ / "m").string(), "");
  ASSERT_FALSE(twice.ok());
  EXPECT_NE(twice.status().message().find("shard 2/3 appears twice"), std::string::npos) << twice.status().message();

  // A shard run with another seed has another config hash.
  RunOptions other = Options("c");
  other.shard = {1, 3};
  other.seed = 99;
  ASSERT_TRUE(RunExperiment(spec, families_, other).ok());
  auto mixed = MergeShards({(dir_ / "a").string(), (dir_ / "c").string()}, families_, (dir_ / "m").string(), "");
  ASSERT_FALSE(mixed.ok());
  EXPECT_NE(mixed.status().message().find("config_hash"), std::string::npos) << mixed.status().message();
}

TEST_F(RunnerTest, MergeRejectsManifestWithoutShardOrWithWrongTypes) {
  const fs::path manifest = dir_ / "x" / "e" / "shard_0_of_1" / "run.json";
  for (const std::string text : {R"({"id":"x"})",
                                 R"({"id":"x","shard":{"index":0,"count":"3"},"config_hash":"h","git_commit":"c",)"
                                 R"("seed":1,"quick":false,"spec_file":"s","complete":true,"trial_ids":[]})",
                                 "[1, 2]"}) {
    ASSERT_TRUE(WriteFileAtomic(manifest.string(), text).ok());
    auto merged = MergeShards({(dir_ / "x").string()}, families_, (dir_ / "y").string(), "");
    ASSERT_FALSE(merged.ok()) << text;
    EXPECT_EQ(merged.status().code(), StatusCode::kInvalidInput) << text;
    EXPECT_NE(merged.status().message().find(manifest.string() + ": corrupt manifest"), std::string::npos)
        << merged.status().message();
  }
}

TEST_F(RunnerTest, FailedSampleIsRecordedAndTheRunGoesOn) {
  const std::string spec = Spec("fail_trials: [draw=4, draw=9]\n");
  auto outcome = RunExperiment(spec, families_, Options("f"));
  ASSERT_TRUE(outcome.ok());
  EXPECT_EQ(outcome->failed_rows, 2u);
  EXPECT_EQ(outcome->planned, 23u);
  const std::string csv = Results("f");
  EXPECT_NE(csv.find("planted failure"), std::string::npos);
  EXPECT_NE(csv.find("draw=22"), std::string::npos);
}

TEST_F(RunnerTest, FirstFailureReasonIsReportedWithTheRun) {
  auto outcome = RunExperiment(Spec("fail_trials: [draw=9, draw=4]\n"), families_, Options("f"));
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  EXPECT_EQ(outcome->first_failure, "trial draw=4 (uniform): planted failure");

  // When the report cannot be written after failed rows, the error gives the first row's reason too.
  const std::string path = (dir_ / "published.yaml").string();
  ASSERT_TRUE(WriteFileAtomic(path, "id: draws\ntitle: Draws\ntask: seeded_draws\ntrials: 3\nfail_trials: [draw=1]\n"
                                    "paper: {citation: none, published: [{quantity: q, metric: nope}]}\n")
                  .ok());
  auto failed = RunExperiment(path, families_, Options("p"));
  ASSERT_FALSE(failed.ok());
  EXPECT_NE(failed.status().message().find("(1 of 3 rows failed; the first: trial draw=1 (uniform): planted failure)"),
            std::string::npos)
      << failed.status().message();
}

TEST_F(RunnerTest, BadSpecIsRejectedBeforeAnyWork) {
  auto unknown = RunExperiment(Spec("trails: 5\n"), families_, Options("u"));
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.status().code(), StatusCode::kInvalidInput);
  EXPECT_NE(unknown.status().message().find("exp.yaml:7:1: trails: unknown key"), std::string::npos)
      << unknown.status().message();
  EXPECT_FALSE(fs::exists(dir_ / "u")) << "work started despite a bad spec";

  const std::string path = (dir_ / "family.yaml").string();
  ASSERT_TRUE(WriteFileAtomic(path, "id: x\ntitle: X\ntask: nope\npaper: {citation: none}\n").ok());
  auto family = RunExperiment(path, families_, Options("u"));
  ASSERT_FALSE(family.ok());
  EXPECT_NE(family.status().message().find("unknown task family 'nope' (valid: seeded_draws)"), std::string::npos)
      << family.status().message();
}

TEST_F(RunnerTest, BadValueHiddenByQuickOverrideIsRejectedInBothModes) {
  const std::string head = "id: draws\ntitle: Draws\ntask: seeded_draws\npaper: {citation: none}\n";
  const std::string written = (dir_ / "written.yaml").string(), quick = (dir_ / "quick.yaml").string();
  ASSERT_TRUE(WriteFileAtomic(written, head + "trials: four\nquick: {trials: 3}\n").ok());
  ASSERT_TRUE(WriteFileAtomic(quick, head + "trials: 3\nquick: {trials: four}\n").ok());
  for (bool with_quick : {true, false}) {
    for (const auto& [path, line_col] : {std::pair{written, ":5:9: trials"}, std::pair{quick, ":6:17: trials"}}) {
      RunOptions o = Options("q");
      o.quick = with_quick;
      auto outcome = RunExperiment(path, families_, o);
      ASSERT_FALSE(outcome.ok()) << path << " quick=" << with_quick;
      EXPECT_EQ(outcome.status().code(), StatusCode::kInvalidInput);
      EXPECT_NE(outcome.status().message().find(path + line_col + ": expected an integer, got 'four'"),
                std::string::npos)
          << outcome.status().message();
    }
  }
  EXPECT_FALSE(fs::exists(dir_ / "q")) << "work started despite a bad spec";
}

TEST_F(RunnerTest, ResumeAfterKillRecomputesOnlyUnfinishedTrials) {
  const std::string spec = Spec("sleep_ms: 20\n");
  ASSERT_TRUE(RunExperiment(spec, families_, Options("ref")).ok());

  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    RunExperiment(spec, families_, Options("killed"));
    ::_exit(0);
  }
  // Wait until some but not all trials are stored, then kill without warning.
  const fs::path trials = dir_ / "killed" / "draws" / "trials";
  for (int i = 0; i < 500; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    size_t n = 0;
    if (fs::exists(trials)) {
      for (const auto& e : fs::directory_iterator(trials)) n += e.path().extension() == ".json";
    }
    if (n >= 5) break;
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
  EXPECT_FALSE(fs::exists(dir_ / "killed" / "draws" / "results.csv"));

  RunOptions resume = Options("killed");
  resume.resume = true;
  auto outcome = RunExperiment(spec, families_, resume);
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  EXPECT_GE(outcome->resumed, 5u);
  EXPECT_LT(outcome->resumed, 23u);
  EXPECT_EQ(outcome->resumed + outcome->computed, 23u);
  EXPECT_EQ(Results("ref"), Results("killed"));

  // Resuming a finished run recomputes nothing.
  auto again = RunExperiment(spec, families_, resume);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again->computed, 0u);
}

// Editing what only the report reads (here the paper block) keeps a run resumable; editing what the
// trials read recomputes them, and says so (outcome.stale).
TEST_F(RunnerTest, ResumeKeepsTrialsWhenOnlyReportKeysChanged) {
  ASSERT_TRUE(RunExperiment(Spec(""), families_, Options("r")).ok());
  RunOptions resume = Options("r");
  resume.resume = true;
  const std::string noted = Spec("stand_in_note: added after the run\n", "noted.yaml");
  auto kept = RunExperiment(noted, families_, resume);
  ASSERT_TRUE(kept.ok()) << kept.status().message();
  EXPECT_EQ(kept->computed, 0u);
  EXPECT_EQ(kept->resumed, 23u);
  EXPECT_EQ(kept->stale, 0u);
  auto changed = RunExperiment(Spec("sleep_ms: 1\n", "changed.yaml"), families_, resume);
  ASSERT_TRUE(changed.ok()) << changed.status().message();
  EXPECT_EQ(changed->computed, 23u);
  EXPECT_EQ(changed->stale, 23u);
}

TEST_F(RunnerTest, StopFlagLeavesAResumableRun) {
  const std::string spec = Spec("sleep_ms: 5\n");
  std::atomic<bool> stop{true};
  RunOptions o = Options("stopped");
  o.stop = &stop;
  auto outcome = RunExperiment(spec, families_, o);
  ASSERT_TRUE(outcome.ok());
  EXPECT_TRUE(outcome->interrupted);
  EXPECT_FALSE(outcome->report_written);
}

// A trial that gives up on a stop request (a training cut short) is not stored: the run stops with the
// trials before it, and --resume computes it to the same results as an uninterrupted run.
TEST_F(RunnerTest, TrialCutShortByAStopIsNotStoredAndResumeComputesIt) {
  const std::string spec = Spec("");
  ASSERT_TRUE(RunExperiment(spec, families_, Options("ref")).ok());
  g_stop_flag = false;
  g_stop_in_trial = "draw=3";
  RunOptions o = Options("cut");
  o.stop = &g_stop_flag;
  auto outcome = RunExperiment(spec, families_, o);
  g_stop_in_trial.clear();
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  EXPECT_TRUE(outcome->interrupted);
  EXPECT_EQ(outcome->computed, 3u);
  EXPECT_EQ(outcome->failed_rows, 0u) << "the cut-short trial's row was counted";
  size_t stored = 0;
  for (const auto& e : fs::directory_iterator(dir_ / "cut" / "draws" / "trials")) stored += e.path().extension() == ".json";
  EXPECT_EQ(stored, 3u);

  g_stop_flag = false;
  RunOptions resume = Options("cut");
  resume.resume = true;
  auto resumed = RunExperiment(spec, families_, resume);
  ASSERT_TRUE(resumed.ok()) << resumed.status().message();
  EXPECT_EQ(resumed->resumed, 3u);
  EXPECT_EQ(resumed->computed, 20u);
  EXPECT_EQ(Results("ref"), Results("cut"));
}

TEST_F(RunnerTest, InterruptedRerunLeavesNoReportOfTheEarlierRun) {
  const std::string spec = Spec("");
  ASSERT_TRUE(RunExperiment(spec, families_, Options("r")).ok());
  const fs::path exp = dir_ / "r" / "draws";
  ASSERT_TRUE(fs::exists(exp / "summary.json"));
  for (bool resume : {false, true}) {
    std::atomic<bool> stop{true};
    RunOptions o = Options("r");
    o.seed = 7;
    o.resume = resume;
    o.stop = &stop;
    auto outcome = RunExperiment(spec, families_, o);
    ASSERT_TRUE(outcome.ok()) << outcome.status().message();
    ASSERT_TRUE(outcome->interrupted);
    for (const char* name : {"summary.json", "results.csv", "report.html", "tables"}) {
      EXPECT_FALSE(fs::exists(exp / name)) << name << " of the earlier run is still there (resume=" << resume << ")";
    }
  }
}

TEST_F(RunnerTest, EmptyOutRootIsRejectedBeforeAnythingIsWritten) {
  const std::string spec = Spec("");
  ASSERT_TRUE(RunExperiment(spec, families_, Options("whole")).ok());  // for the merge below
  for (int i = 0; i < 2; ++i) {
    RunOptions o = Options("parts");
    o.shard = {i, 2};
    ASSERT_TRUE(RunExperiment(spec, families_, o).ok());
  }
  const fs::path cwd = fs::current_path();
  fs::create_directories(dir_ / "cwd");
  fs::current_path(dir_ / "cwd");
  RunOptions empty = Options("");
  empty.out_root = "";
  auto run = RunExperiment(spec, families_, empty);
  auto merged = MergeShards({(dir_ / "parts").string()}, families_, "", "");
  fs::current_path(cwd);
  ASSERT_FALSE(run.ok());
  EXPECT_EQ(run.status().code(), StatusCode::kInvalidInput);
  EXPECT_NE(run.status().message().find("--out"), std::string::npos) << run.status().message();
  ASSERT_FALSE(merged.ok());
  EXPECT_EQ(merged.status().code(), StatusCode::kInvalidInput);
  EXPECT_TRUE(fs::is_empty(dir_ / "cwd")) << "wrote into the current directory";
}

TEST_F(RunnerTest, SecondRunIntoABusyFolderIsRefusedNamingTheHolder) {
  const std::string spec = Spec("sleep_ms: 20\n");
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    RunExperiment(spec, families_, Options("busy"));
    ::_exit(0);
  }
  // The holder has started once its run.json exists.
  const fs::path manifest = dir_ / "busy" / "draws" / "run.json";
  for (int i = 0; i < 500 && !fs::exists(manifest); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  auto second = RunExperiment(spec, families_, Options("busy"));
  RunOptions shard = Options("busy");  // a shard has its own folder and lock
  shard.shard = {1, 2};
  auto shard_run = RunExperiment(spec, families_, shard);
  ::waitpid(pid, nullptr, 0);
  ASSERT_FALSE(second.ok());
  EXPECT_EQ(second.status().code(), StatusCode::kInvalidInput);
  EXPECT_NE(second.status().message().find("(pid " + std::to_string(pid) + ")"), std::string::npos)
      << second.status().message();
  EXPECT_TRUE(shard_run.ok()) << shard_run.status().message();

  // The lock ends with its holder.
  EXPECT_TRUE(RunExperiment(spec, families_, Options("busy")).ok());
}

TEST_F(RunnerTest, RepeatedListElementIsReportedAtItsFileLineCol) {
  auto outcome = RunExperiment(Spec("names: [can, can, mug]\n"), families_, Options("dup"));
  ASSERT_FALSE(outcome.ok());
  EXPECT_EQ(outcome.status().code(), StatusCode::kInvalidInput);
  EXPECT_NE(outcome.status().message().find("exp.yaml:7:14: names[1]: 'can' repeats names[0]"), std::string::npos)
      << outcome.status().message();
  EXPECT_FALSE(fs::exists(dir_ / "dup"));

  // Also in the view of the file that is not run (here: the full list, under --quick).
  RunOptions quick = Options("dup");
  quick.quick = true;
  auto hidden = RunExperiment(Spec("names: [can, can, mug]\nquick: {names: [can]}\n"), families_, quick);
  ASSERT_FALSE(hidden.ok());
  EXPECT_NE(hidden.status().message().find("exp.yaml:7:14: names[1]: 'can' repeats names[0]"), std::string::npos)
      << hidden.status().message();
  EXPECT_FALSE(fs::exists(dir_ / "dup"));
}

TEST_F(RunnerTest, ResumeSweepsTempFilesOfDeadWriters) {
  const std::string spec = Spec("");
  ASSERT_TRUE(RunExperiment(spec, families_, Options("k")).ok());
  const pid_t dead = ::fork();  // a pid that has ended (and been reaped)
  ASSERT_GE(dead, 0);
  if (dead == 0) ::_exit(0);
  ::waitpid(dead, nullptr, 0);
  const std::string suffix = ".tmp." + std::to_string(dead) + ".0";
  const std::string mine = ".tmp." + std::to_string(::getpid()) + ".0";
  const fs::path trials = dir_ / "k" / "draws" / "trials", cache = dir_ / "cache" / "ab";
  const std::vector<fs::path> stale = {trials / ("0123.json" + suffix), dir_ / "k" / "draws" / ("run.json" + suffix),
                                       cache / ("ab12.blob" + suffix)};
  const std::vector<fs::path> kept = {trials / ("4567.json" + mine), cache / ("ab34.blob" + suffix + "x"),
                                      cache / ("ab56.blob" + std::string(".tmp.") + std::to_string(dead) + ".1")};
  for (const auto& p : stale) ASSERT_TRUE(WriteFileAtomic(p.string(), "partial").ok());
  for (const auto& p : kept) ASSERT_TRUE(WriteFileAtomic(p.string(), "partial").ok());
  const auto old = fs::file_time_type::clock::now() - std::chrono::hours(1);
  fs::last_write_time(cache / ("ab12.blob" + suffix), old);  // cache entries must also be old: other hosts share it
  fs::last_write_time(cache / ("ab34.blob" + suffix + "x"), old);

  RunOptions resume = Options("k");
  resume.resume = true;
  resume.cache_dir = (dir_ / "cache").string();
  ASSERT_TRUE(RunExperiment(spec, families_, resume).ok());
  for (const auto& p : stale) EXPECT_FALSE(fs::exists(p)) << p;
  for (const auto& p : kept) EXPECT_TRUE(fs::exists(p)) << p;
}

TEST_F(RunnerTest, OutRootThatIsAFileIsBadInput) {
  ASSERT_TRUE(WriteFileAtomic((dir_ / "file").string(), "x").ok());
  for (const std::string out : {"file", "file/sub"}) {
    RunOptions o = Options(out);
    auto outcome = RunExperiment(Spec(""), families_, o);
    ASSERT_FALSE(outcome.ok()) << out;
    EXPECT_EQ(outcome.status().code(), StatusCode::kInvalidInput) << outcome.status().message();
    EXPECT_NE(outcome.status().message().find((dir_ / "file").string() + " is not a directory"), std::string::npos)
        << outcome.status().message();
  }
}

TEST(ShardTest, ParseAndSlurmEnvironment) {
  EXPECT_EQ(ParseShard("1/3").value().index, 1);
  EXPECT_FALSE(ParseShard("3/3").ok());
  EXPECT_FALSE(ParseShard("a/3").ok());
  EXPECT_FALSE(ParseShard("1").ok());
  EXPECT_EQ(ShardIndices(7, {1, 3}), (std::vector<size_t>{1, 4}));
  ::setenv("SLURM_ARRAY_TASK_ID", "5", 1);
  ::setenv("SLURM_ARRAY_TASK_MIN", "4", 1);
  ::setenv("SLURM_ARRAY_TASK_COUNT", "3", 1);
  auto s = ShardFromSlurmEnvironment();
  ::unsetenv("SLURM_ARRAY_TASK_ID");
  ::unsetenv("SLURM_ARRAY_TASK_MIN");
  ::unsetenv("SLURM_ARRAY_TASK_COUNT");
  ASSERT_TRUE(s.ok());
  ASSERT_TRUE(s->has_value());
  EXPECT_EQ((*s)->index, 1);
  EXPECT_EQ((*s)->count, 3);
}

TEST(ShardTest, SlurmTaskIdThatIsNotANumberIsRejected) {
  ::setenv("SLURM_ARRAY_TASK_ID", "abc", 1);
  ::setenv("SLURM_ARRAY_TASK_COUNT", "3", 1);
  auto s = ShardFromSlurmEnvironment();
  ::unsetenv("SLURM_ARRAY_TASK_ID");
  ::unsetenv("SLURM_ARRAY_TASK_COUNT");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.status().code(), StatusCode::kInvalidInput);
  EXPECT_NE(s.status().message().find("SLURM_ARRAY_TASK_ID='abc'"), std::string::npos) << s.status().message();
}

TEST(SeedTest, NegativeOrNonNumericSeedIsRejected) {
  EXPECT_EQ(ParseSeed("7").value(), 7u);
  EXPECT_EQ(ParseSeed("18446744073709551615").value(), 18446744073709551615ull);
  for (const char* bad : {"-1", "", "abc", "7x", " 7", "18446744073709551616", "1e3"}) {
    auto seed = ParseSeed(bad);
    ASSERT_FALSE(seed.ok()) << bad;
    EXPECT_EQ(seed.status().code(), StatusCode::kInvalidInput) << bad;
  }
}

TEST_F(RunnerTest, MoreShardsThanTrialsIsRejectedBeforeAnyWork) {
  for (const ShardSpec shard : {ShardSpec{5, 1000}, ShardSpec{0, 24}}) {
    RunOptions o = Options("empty");
    o.shard = shard;
    auto outcome = RunExperiment(Spec(""), families_, o);  // 23 trials
    ASSERT_FALSE(outcome.ok());
    EXPECT_EQ(outcome.status().code(), StatusCode::kInvalidInput);
    EXPECT_NE(outcome.status().message().find(": the plan has 23 trials, so at most 23 shards"), std::string::npos)
        << outcome.status().message();
  }
  EXPECT_FALSE(fs::exists(dir_ / "empty"));
  RunOptions most = Options("most");
  most.shard = {22, 23};
  EXPECT_TRUE(RunExperiment(Spec(""), families_, most).ok());
}

}  // namespace
}  // namespace perceptbench::experiments

namespace perceptbench::experiments {
namespace {

// Per-trial artifacts: one folder per trial, the row names the file by its path relative to the
// experiment folder, the report links it, and nothing is left in staging.
TEST_F(RunnerTest, ArtifactsAreWrittenPerTrialNamedInRowsAndLinked) {
  ASSERT_TRUE(RunExperiment(Spec("artifacts: true\n"), families_, Options("a", 2)).ok());
  const auto files = Artifacts("a");
  EXPECT_EQ(files.size(), 23u);
  EXPECT_FALSE(fs::exists(dir_ / "a" / "draws" / "artifacts" / ".staging"));
  auto report = reports::ReadExperimentDir((dir_ / "a" / "draws").string());
  ASSERT_TRUE(report.ok()) << report.status().message();
  const std::string html = ReadFile((dir_ / "a" / "draws" / "report.html").string()).value();
  for (const auto& row : report->rows) {
    const std::string path = row.labels.at("draws_file");
    EXPECT_EQ(path, ArtifactStore::RelativeFolder(row.trial_id) + "/draws.txt");
    const auto text = ReadFile((dir_ / "a" / "draws" / path).string());
    ASSERT_TRUE(text.ok()) << path;
    EXPECT_EQ(*text, std::to_string(row.values.at("a")) + " " + std::to_string(row.values.at("b")) + " " +
                         std::to_string(row.values.at("c")) + "\n");
    EXPECT_NE(html.find("<a href=\"" + path + "\">draws_file</a>"), std::string::npos) << path;
  }
  // A run that is not resumed starts without the earlier run's artifacts.
  ASSERT_TRUE(RunExperiment(Spec(""), families_, Options("a")).ok());
  EXPECT_TRUE(Artifacts("a").empty());
}

TEST_F(RunnerTest, MergeCarriesTheShardsArtifacts) {
  const std::string spec = Spec("artifacts: true\n");
  ASSERT_TRUE(RunExperiment(spec, families_, Options("whole")).ok());
  for (int i = 0; i < 3; ++i) {
    RunOptions o = Options("parts", 2);
    o.shard = {i, 3};
    ASSERT_TRUE(RunExperiment(spec, families_, o).ok());
  }
  // An earlier report's artifact in the merge target does not survive the merge.
  ASSERT_TRUE(WriteFileAtomic((dir_ / "merged" / "draws" / "artifacts" / "old-0" / "x.txt").string(), "old").ok());
  auto merged = MergeShards({(dir_ / "parts").string()}, families_, (dir_ / "merged").string(), "test");
  ASSERT_TRUE(merged.ok()) << merged.status().message();
  EXPECT_EQ(Results("merged"), Results("whole"));
  EXPECT_EQ(Artifacts("merged").size(), 23u);
  EXPECT_EQ(Artifacts("merged"), Artifacts("whole"));
}

TEST_F(RunnerTest, ResumeKeepsFinishedTrialsArtifactsAndReplacesRerunOnes) {
  const std::string spec = Spec("artifacts: true\n");
  ASSERT_TRUE(RunExperiment(spec, families_, Options("ref")).ok());
  ASSERT_TRUE(RunExperiment(spec, families_, Options("r")).ok());
  const fs::path exp = dir_ / "r" / "draws";
  const ArtifactStore artifacts((exp / "artifacts").string());
  const TrialStore store((exp / "trials").string());
  // As a kill leaves things: draw=3 finished and stored (a stray file planted in its folder shows it is
  // kept as it is); draw=4 moved in place but not stored; draw=5 half-written in staging, not stored.
  ASSERT_TRUE(WriteFileAtomic(artifacts.FolderFor("draw=3") + "/kept.txt", "kept").ok());
  ASSERT_TRUE(WriteFileAtomic(artifacts.FolderFor("draw=4") + "/stale.txt", "stale").ok());
  ASSERT_TRUE(fs::remove(store.PathFor("draw=4")));
  ASSERT_TRUE(WriteFileAtomic(artifacts.StagingFor("draw=5") + "/draws.txt", "half").ok());
  ASSERT_TRUE(fs::remove(store.PathFor("draw=5")));
  RunOptions resume = Options("r");
  resume.resume = true;
  auto outcome = RunExperiment(spec, families_, resume);
  ASSERT_TRUE(outcome.ok()) << outcome.status().message();
  EXPECT_EQ(outcome->computed, 2u);
  EXPECT_FALSE(fs::exists(exp / "artifacts" / ".staging"));
  auto files = Artifacts("r");
  EXPECT_EQ(files.erase(ArtifactStore::FolderName("draw=3") + "/kept.txt"), 1u);
  EXPECT_EQ(files, Artifacts("ref"));  // draw=4's stale file is gone, draw=5 is complete
  EXPECT_EQ(Results("r"), Results("ref"));
}

TEST(ArtifactStoreTest, FolderNamesAreReadableDistinctAndSafe) {
  EXPECT_EQ(ArtifactStore::FolderName("max_epochs=1/model=cup_00").substr(0, 26), "max_epochs=1_model=cup_00-");
  EXPECT_NE(ArtifactStore::FolderName("a/b"), ArtifactStore::FolderName("a_b"));
  EXPECT_EQ(ArtifactStore::FolderName("a/b"), ArtifactStore::FolderName("a/b"));
  const std::string odd = ArtifactStore::FolderName("../x y:\"<z>\"" + std::string(200, 'k'));
  EXPECT_EQ(odd.find('/'), std::string::npos);
  EXPECT_EQ(odd.size(), 80u + 9u);
  EXPECT_EQ(ArtifactStore::RelativeFolder("t=1"), "artifacts/" + ArtifactStore::FolderName("t=1"));
}

TEST(ArtifactStoreTest, ArtifactNamesMustBePlainFileNames) {
  const fs::path dir = fs::temp_directory_path() / ("pb_artifacts_" + std::to_string(::getpid()));
  for (const char* bad : {"", ".hidden", "../escape.txt", "a/b.png", "sp ace.png"}) {
    EXPECT_EQ(WriteArtifactFile(dir.string(), bad, "x").code(), StatusCode::kInvalidInput) << bad;
  }
  EXPECT_TRUE(WriteArtifactFile(dir.string(), "picture_1.png", "x").ok());
  EXPECT_EQ(ReadFile((dir / "picture_1.png").string()).value(), "x");
  fs::remove_all(dir);
  // Outside a run no trial is in flight: nothing is written.
  WorkerContext context(0);
  EXPECT_EQ(context.WriteArtifact("x.txt", "x").status().code(), StatusCode::kUnavailable);
  EXPECT_EQ(context.TrialId("own"), "own");
  context.BeginTrial("planned/own", dir.string());
  EXPECT_EQ(context.TrialId("own"), "planned/own");
  EXPECT_EQ(context.WriteArtifact("x.txt", "x").value(), ArtifactStore::RelativeFolder("planned/own") + "/x.txt");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace perceptbench::experiments
