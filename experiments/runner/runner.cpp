#include "experiments/runner/runner.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <thread>

#include "datasets/core/atomic_file.h"
#include "datasets/core/data_files.h"
#include "datasets/core/stop_token.h"
#include "experiments/families/kit/row_schema.h"
#include "experiments/runner/artifact_store.h"
#include "experiments/runner/library_output.h"
#include "experiments/runner/provenance.h"
#include "experiments/runner/report_output.h"
#include "experiments/runner/run_manifest.h"
#include "experiments/runner/thread_budget.h"
#include "experiments/runner/trial_store.h"
#include "reports/history.h"
#include "reports/html_writer.h"
#include "reports/report_writer.h"

namespace perceptbench::experiments {
namespace fs = std::filesystem;
using nlohmann::json;

std::string ShardSpec::DirName() const {
  return "shard_" + std::to_string(index) + "_of_" + std::to_string(count);
}

Result<ShardSpec> ParseShard(const std::string& text) {
  const auto slash = text.find('/');
  auto bad = [&] { return InvalidInput("--shard: expected I/N with 0 <= I < N, got '" + text + "'"); };
  if (slash == std::string::npos) return bad();
  try {
    size_t used_i = 0, used_n = 0;
    const std::string i_text = text.substr(0, slash), n_text = text.substr(slash + 1);
    ShardSpec s{std::stoi(i_text, &used_i), std::stoi(n_text, &used_n)};
    if (used_i != i_text.size() || used_n != n_text.size() || s.count < 1 || s.index < 0 || s.index >= s.count) {
      return bad();
    }
    return s;
  } catch (const std::exception&) {
    return bad();
  }
}

namespace {

// A whole decimal number, all of `text` (no sign, no spaces, no trailing characters).
std::optional<unsigned long long> ParseDecimal(const std::string& text) {
  if (text.empty() || text.size() > 20 || text.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
  errno = 0;
  const unsigned long long v = std::strtoull(text.c_str(), nullptr, 10);
  if (errno != 0) return std::nullopt;
  return v;
}

}  // namespace

Result<std::optional<ShardSpec>> ShardFromSlurmEnvironment() {
  const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
  const char* count = std::getenv("SLURM_ARRAY_TASK_COUNT");
  if (id == nullptr || count == nullptr) return std::optional<ShardSpec>();
  const char* min = std::getenv("SLURM_ARRAY_TASK_MIN");
  auto number = [](const char* name, const char* text) -> Result<long long> {
    const auto v = ParseDecimal(text);
    if (!v || *v > static_cast<unsigned long long>(std::numeric_limits<int>::max())) {
      return InvalidInput(std::string(name) + "='" + text + "': expected a whole number");
    }
    return static_cast<long long>(*v);
  };
  PB_ASSIGN_OR_RETURN(const long long task, number("SLURM_ARRAY_TASK_ID", id));
  PB_ASSIGN_OR_RETURN(const long long n, number("SLURM_ARRAY_TASK_COUNT", count));
  long long base = 0;
  if (min != nullptr) {
    PB_ASSIGN_OR_RETURN(base, number("SLURM_ARRAY_TASK_MIN", min));
  }
  PB_ASSIGN_OR_RETURN(ShardSpec s, ParseShard(std::to_string(task - base) + "/" + std::to_string(n)));
  return std::optional<ShardSpec>(s);
}

Result<uint64_t> ParseSeed(const std::string& text) {
  const auto v = ParseDecimal(text);
  if (!v) return InvalidInput("--seed: expected a whole number in [0, 2^64), got '" + text + "'");
  return static_cast<uint64_t>(*v);
}

std::vector<size_t> ShardIndices(size_t total, const ShardSpec& shard) {
  std::vector<size_t> out;
  for (size_t i = shard.index; i < total; i += shard.count) out.push_back(i);
  return out;
}

namespace {

/// A family that declares its row fields (kit::RowSchema) writes only those: anything else is a bug
/// in the family (a typo'd key would silently start a new CSV column).
void CheckRowFields(const PlannedExperiment& plan, const std::vector<reports::ResultRow>& rows) {
  const kit::RowSchema* schema = plan.RowFields();
  if (schema == nullptr) return;
  for (const auto& row : rows) {
    const Status s = schema->CheckRow(row);
    PB_CHECK(s.ok()) << s.message();
  }
}

std::string Absolute(const std::string& p) { return fs::absolute(p).lexically_normal().string(); }

// An exclusive flock(2) on <dir>/.lock while the object lives, so two runs never write one folder at
// once; the file holds the holder's pid for the refusal message. The kernel drops the lock when the
// process ends, however it ends, so a killed run leaves no stale lock.
class FolderLock {
 public:
  static Result<std::unique_ptr<FolderLock>> Acquire(const fs::path& dir) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) return IoError(dir.string() + ": cannot create: " + ec.message());
    const std::string path = (dir / ".lock").string();
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) return IoError(path + ": cannot open: " + std::strerror(errno));
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      char holder[32] = {0};
      const ssize_t n = ::pread(fd, holder, sizeof(holder) - 1, 0);
      ::close(fd);
      if (err != EWOULDBLOCK) return IoError(path + ": cannot lock: " + std::strerror(err));
      const std::string pid = n > 0 ? std::string(holder, static_cast<size_t>(n)) : "unknown";
      return InvalidInput(dir.string() + ": another perceptbench run (pid " + pid +
                          ") is writing this folder; wait for it to end or choose another --out");
    }
    const std::string pid = std::to_string(::getpid());
    if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
      const std::string error = std::strerror(errno);
      ::close(fd);
      return IoError(path + ": cannot write the holder's pid: " + error);
    }
    return std::unique_ptr<FolderLock>(new FolderLock(fd));
  }
  ~FolderLock() { ::close(fd_); }
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  explicit FolderLock(int fd) : fd_(fd) {}
  int fd_;
};

// The writer's pid of a WriteFileAtomic temp file "<name>.tmp.<pid>.<n>", or 0 for other names.
pid_t TempFileWriter(const std::string& name) {
  const size_t tmp = name.rfind(".tmp.");
  if (tmp == std::string::npos) return 0;
  const std::string rest = name.substr(tmp + 5);  // "<pid>.<n>"
  const size_t dot = rest.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == rest.size() ||
      rest.find_first_not_of("0123456789.") != std::string::npos || rest.find('.', dot + 1) != std::string::npos) {
    return 0;
  }
  return static_cast<pid_t>(std::strtol(rest.substr(0, dot).c_str(), nullptr, 10));
}

// Removes temp files that a killed writer left in `dir` (and its sub-folders when `recursive`): those
// whose pid is not a live process here. `min_age` spares younger ones, for folders shared with
// processes on other hosts (a render cache on a network file system), whose pids mean nothing here.
void RemoveStaleTempFiles(const fs::path& dir, bool recursive, std::chrono::seconds min_age) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return;
  auto sweep = [&](const fs::directory_entry& e) {
    if (!e.is_regular_file(ec)) return;
    const pid_t pid = TempFileWriter(e.path().filename().string());
    if (pid <= 0 || pid == ::getpid() || !(::kill(pid, 0) != 0 && errno == ESRCH)) return;
    if (min_age.count() > 0 && fs::file_time_type::clock::now() - e.last_write_time(ec) < min_age) return;
    fs::remove(e.path(), ec);
  };
  try {  // best effort: a folder that cannot be listed keeps its temp files
    if (recursive) {
      for (const auto& e : fs::recursive_directory_iterator(dir, fs::directory_options::skip_permission_denied)) sweep(e);
    } else {
      for (const auto& e : fs::directory_iterator(dir)) sweep(e);
    }
  } catch (const fs::filesystem_error&) {
  }
}

// The run.json of a run of `spec` (shard `shard`, its `trial_ids`) from the source tree in state `git`.
RunManifest ManifestOf(const ExperimentSpec& spec, const ShardSpec& shard, const std::vector<std::string>& trial_ids,
                       const GitState& git, bool complete) {
  RunManifest m;
  m.id = spec.id;
  m.spec_file = Absolute(spec.file);
  m.quick = spec.size == RunSize::kQuick;
  m.size = ToString(spec.size);
  m.seed = spec.seed;
  m.config_hash = spec.config_hash;
  m.git_commit = git.commit;
  m.git_dirty = git.dirty;
  m.shard_index = shard.index;
  m.shard_count = shard.count;
  m.trial_ids = trial_ids;
  m.complete = complete;
  m.data_files = DataFilesRead();
  return m;
}

// A resumed run keeps the data files its earlier part read (run.json "data_files"); an unreadable or
// corrupt run.json adds none.
void RecordEarlierDataFiles(const fs::path& manifest) {
  auto text = ReadFile(manifest.string());
  if (!text.ok()) return;
  auto m = ParseRunManifest(*text, manifest.string());
  if (!m.ok()) return;
  for (const auto& path : m->data_files) RecordDataFileRead(path);
}

// Runs `indices` of the plan on `threads` workers; each finished trial's artifacts are moved in place,
// then the trial is stored.
struct ExecuteResult {
  std::vector<std::vector<reports::ResultRow>> rows_by_index;  // sized like the plan
  size_t computed = 0, resumed = 0, stale = 0;
  uint64_t cache_hits = 0, cache_misses = 0;
  bool interrupted = false;
  std::string renderer_description;
};

// Trial `i` of `plan` in `context`: its rows checked against the family's schema, or one failed row
// when it throws (a method that throws fails its sample, not the run).
std::vector<reports::ResultRow> RunGuarded(const PlannedExperiment& plan, size_t i, WorkerContext& context) {
  try {
    std::vector<reports::ResultRow> rows = plan.RunTrial(i, context);
    CheckRowFields(plan, rows);
    return rows;
  } catch (const std::exception& e) {
    reports::ResultRow row;
    row.trial_id = plan.TrialIds()[i];
    row.method = "-";
    row.status = reports::RowStatus::kFailed;
    row.message = std::string("exception: ") + e.what();
    return {row};
  }
}

// Whether a trial that has just ended may have been cut short by a stop request (WorkerContext::stop:
// a training given up half way fails its rows): it has a failed row and a stop was requested. Such a
// trial is not stored, so --resume computes it again (trials are deterministic, so a real failure
// comes back as it was).
bool CutShortByStop(const std::vector<reports::ResultRow>& rows, const RunOptions& options) {
  if (options.stop == nullptr || !options.stop->load()) return false;
  return std::any_of(rows.begin(), rows.end(), [](const auto& r) { return r.status == reports::RowStatus::kFailed; });
}

// With --resume, moves the stored rows of `indices` whose config hash matches into `out` and returns
// the indices still to run (stale ones included).
Result<std::vector<size_t>> ResumeStored(const ExperimentSpec& spec, const std::vector<std::string>& ids,
                                         const std::vector<size_t>& indices, const TrialStore& store,
                                         const RunOptions& options, ExecuteResult* out) {
  std::vector<size_t> todo;
  for (size_t i : indices) {
    if (options.resume) {
      PB_ASSIGN_OR_RETURN(auto stored, store.Read(ids[i]));
      if (stored && stored->config_hash == spec.config_hash) {
        out->rows_by_index[i] = std::move(stored->rows);
        ++out->resumed;
        continue;
      }
      if (stored) ++out->stale;
    }
    todo.push_back(i);
  }
  if (out->stale > 0 && options.progress != Progress::Mode::kQuiet) {
    // Said before the work starts, so that a user who edited the file by mistake can stop here: the
    // stale trials stay stored until each is recomputed.
    std::fprintf(stderr,
                 "%s: --resume: %zu stored trial(s) were computed with another configuration (config hash "
                 "differs: a key the trials depend on changed) and will be recomputed\n",
                 spec.id.c_str(), out->stale);
  }
  return todo;
}

Result<ExecuteResult> Execute(const ExperimentSpec& spec, const PlannedExperiment& plan,
                              const std::vector<size_t>& indices, const TrialStore& store,
                              const ArtifactStore& artifacts, const RunOptions& options) {
  const auto& ids = plan.TrialIds();
  ExecuteResult out;
  out.rows_by_index.resize(ids.size());
  PB_ASSIGN_OR_RETURN(const std::vector<size_t> todo, ResumeStored(spec, ids, indices, store, options, &out));
  std::atomic<size_t> next{0};
  std::mutex mutex;
  Status first_error;
  const LibraryOutputCapture capture(options.capture_library_output);  // before the workers start
  Progress progress(spec.id, todo.size(), options.progress, capture.terminal());
  // --threads is the ceiling for every thread of the run, helper pools and TBB loops included.
  const ThreadBudget::Scope budget(options.threads);
  auto worker = [&](int worker_index) {
    const ThreadBudget::Worker held;
    WorkerContext context(worker_index, options.cache_dir, StopToken(options.stop), options.cache_max_bytes);
    for (;;) {
      if (options.stop && options.stop->load()) break;
      const size_t k = next++;
      if (k >= todo.size()) break;
      const size_t i = todo[k];
      context.BeginTrial(ids[i], artifacts.StagingFor(ids[i]));
      std::vector<reports::ResultRow> rows = RunGuarded(plan, i, context);
      context.EndTrial();
      if (CutShortByStop(rows, options)) break;  // its staged artifacts go with RemoveStaging
      Status written = artifacts.Commit(ids[i]);
      if (written.ok()) written = store.Write({ids[i], spec.config_hash, rows});
      std::lock_guard<std::mutex> lock(mutex);
      if (!written.ok() && first_error.ok()) first_error = written;
      out.rows_by_index[i] = std::move(rows);
      ++out.computed;
      progress.Advance();
    }
    std::lock_guard<std::mutex> lock(mutex);
    out.cache_hits += context.cache_hits();
    out.cache_misses += context.cache_misses();
    auto renderer = context.RendererIfCreated();
    if (renderer != nullptr && out.renderer_description.empty()) out.renderer_description = renderer->Description();
  };
  const int threads = std::max(1, std::min<int>(options.threads, static_cast<int>(std::max<size_t>(1, todo.size()))));
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker, t);
  for (auto& t : pool) t.join();
  PB_RETURN_IF_ERROR(first_error);
  out.interrupted = out.computed + out.resumed < indices.size();
  return out;
}

// Removes the report files of an earlier run from an experiment folder (summary.json first: its
// absence marks the folder incomplete), so that a new run never leaves results its run.json does not
// describe.
Status RemoveReportFiles(const fs::path& exp_dir) {
  for (const char* name : {"summary.json", "results.csv", "report.html", "tables"}) {
    std::error_code ec;
    fs::remove_all(exp_dir / name, ec);
    if (ec) return IoError((exp_dir / name).string() + ": cannot remove the earlier run's report: " + ec.message());
  }
  return Status::Ok();
}

// The first list in the document with a scalar element equal to an earlier one, as an error at the
// repeat ("file:line:col: path[2]: 'can' repeats path[0]"); Ok when no list repeats an element.
Status FindRepeatedListElement(const std::string& file, const YAML::Node& node, const std::string& path) {
  if (node.IsMap()) {
    for (const auto& kv : node) {
      const std::string key = kv.first.Scalar();
      PB_RETURN_IF_ERROR(FindRepeatedListElement(file, kv.second, path.empty() ? key : path + "." + key));
    }
  } else if (node.IsSequence()) {
    std::map<std::string, size_t> first;
    auto element = [&](size_t i) { return path + "[" + std::to_string(i) + "]"; };
    for (size_t i = 0; i < node.size(); ++i) {
      if (node[i].IsScalar()) {
        const auto [it, inserted] = first.emplace(node[i].Scalar(), i);
        if (!inserted) {
          const YAML::Mark mark = node[i].Mark();
          return InvalidInput(file + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1) + ": " +
                              element(i) + ": '" + node[i].Scalar() + "' repeats " + element(it->second));
        }
      }
      PB_RETURN_IF_ERROR(FindRepeatedListElement(file, node[i], element(i)));
    }
  }
  return Status::Ok();
}

size_t CountFailed(const std::vector<reports::ResultRow>& rows) {
  return std::count_if(rows.begin(), rows.end(), [](const auto& r) { return r.status == reports::RowStatus::kFailed; });
}

// RunOutcome::first_failure (first_skip) of `rows` (in plan order): the first row of that status.
std::string FirstFailure(const std::vector<reports::ResultRow>& rows,
                         reports::RowStatus status = reports::RowStatus::kFailed) {
  for (const auto& r : rows) {
    if (r.status == status) return "trial " + r.trial_id + " (" + r.method + "): " + r.message;
  }
  return "";
}

// The row counts of a RunOutcome.
void SetRowCounts(const std::vector<reports::ResultRow>& rows, RunOutcome* outcome) {
  outcome->rows = rows.size();
  outcome->failed_rows = CountFailed(rows);
  outcome->first_failure = FirstFailure(rows);
  outcome->skipped_rows =
      std::count_if(rows.begin(), rows.end(), [](const auto& r) { return r.status == reports::RowStatus::kSkipped; });
  outcome->first_skip = FirstFailure(rows, reports::RowStatus::kSkipped);
}

// A report that cannot be written after failed rows mostly fails because of them (no metric to
// compare, no table to fill): the status then also gives the first row's reason.
Status WithFirstFailure(const Status& s, const std::vector<reports::ResultRow>& rows) {
  const size_t failed = CountFailed(rows);
  if (s.ok() || failed == 0) return s;
  return Status(s.code(), s.message() + " (" + std::to_string(failed) + " of " + std::to_string(rows.size()) +
                              " rows failed; the first: " + FirstFailure(rows) + ")");
}

// Trial ids are unique. Duplicates mostly come from a list in the file that names something twice
// ([can, can, mug]): the error points at the repeat.
Status CheckUniqueTrialIds(const ExperimentSpec& spec, const PlannedExperiment& plan) {
  const auto& ids = plan.TrialIds();
  if (std::set<std::string>(ids.begin(), ids.end()).size() == ids.size()) return Status::Ok();
  const Status repeat = FindRepeatedListElement(spec.file, spec.root.yaml(), "");
  if (!repeat.ok()) return InvalidInput(repeat.message() + " (so the plan has duplicate trial ids)");
  return InternalError(spec.id + ": the family planned duplicate trial ids");
}

// --out must name a folder that exists or can be made: not empty (that would be the current
// directory), and neither it nor a parent an existing non-folder.
Status CheckOutRoot(const std::string& out_root) {
  if (out_root.empty()) return InvalidInput("--out: empty path (name an output root, e.g. reports/out)");
  std::error_code ec;
  for (fs::path p = out_root; !p.empty(); p = p.parent_path()) {
    if (fs::exists(p, ec) && !fs::is_directory(p, ec)) {
      return InvalidInput("--out " + out_root + ": " + p.string() + " is not a directory");
    }
    if (p == p.parent_path()) break;
  }
  return Status::Ok();
}

// The file's other sizes (quick, default, full) are planned too, so a bad value in a key that one
// size overrides is not hidden from runs at the others (CI runs quick, scripts/run.sh default).
Status PlanOtherSizes(const std::string& spec_path, const ExperimentSpec& spec, const FamilyRegistry& families,
                      const RunOptions& options) {
  std::set<std::string> planned = {spec.config_hash};
  for (RunSize size : kAllRunSizes) {
    if (size == spec.size) continue;
    const std::string view = std::string("at --size ") + ToString(size);
    auto in_view = [&](const Status& s) { return s.ok() ? s : Status(s.code(), s.message() + " (" + view + ")"); };
    auto other = LoadExperimentSpec(spec_path, size, options.seed);
    if (!other.ok()) return in_view(other.status());
    if (!planned.insert(other->config_hash).second) continue;
    auto other_plan = families.Plan(*other);
    if (!other_plan.ok()) return in_view(other_plan.status());
    PB_RETURN_IF_ERROR(in_view(other->root.CheckAllKeysUsed()));
    PB_RETURN_IF_ERROR(in_view(CheckUniqueTrialIds(*other, **other_plan)));
  }
  return Status::Ok();
}

// Plans the other sizes of the file too, so that a typo in a block the run does not use is caught now. The
// data files those plans read are not files this run reads: the log is put back as it was.
Status CheckOtherSizes(const std::string& spec_path, const ExperimentSpec& spec, const FamilyRegistry& families,
                       const RunOptions& options) {
  const std::vector<std::string> read_by_this_size = DataFilesRead();
  const Status status = PlanOtherSizes(spec_path, spec, families, options);
  ResetDataFileLog();
  for (const std::string& path : read_by_this_size) RecordDataFileRead(path);
  return status;
}

}  // namespace

Result<CheckedPlan> PlanExperiment(const std::string& spec_path, const FamilyRegistry& families,
                                   const RunOptions& options) {
  PB_ASSIGN_OR_RETURN(ExperimentSpec spec, LoadExperimentSpec(spec_path, options.size, options.seed));
  PB_ASSIGN_OR_RETURN(std::unique_ptr<PlannedExperiment> plan, families.Plan(spec));
  PB_RETURN_IF_ERROR(spec.root.CheckAllKeysUsed());  // unknown keys: rejected before any work
  PB_RETURN_IF_ERROR(CheckUniqueTrialIds(spec, *plan));
  PB_RETURN_IF_ERROR(CheckOtherSizes(spec_path, spec, families, options));
  const auto& ids = plan->TrialIds();
  if (options.shard.count > 1 && static_cast<size_t>(options.shard.count) > ids.size()) {  // some shards would be empty
    return InvalidInput(spec.file + ": shard " + std::to_string(options.shard.index) + "/" +
                        std::to_string(options.shard.count) + ": the plan has " + std::to_string(ids.size()) +
                        (ids.size() == 1 ? " trial, so at most 1 shard" : " trials, so at most " +
                                                                             std::to_string(ids.size()) + " shards"));
  }
  return CheckedPlan{std::move(spec), std::move(plan)};
}

Result<RunOutcome> RunExperiment(const std::string& spec_path, const FamilyRegistry& families, const RunOptions& options) {
  PB_RETURN_IF_ERROR(CheckOutRoot(options.out_root));
  ResetDataFileLog();  // summary.json reports the data files this experiment reads (planning included)
  PB_ASSIGN_OR_RETURN(CheckedPlan checked, PlanExperiment(spec_path, families, options));
  // Read once, before any work: a tracked file edited or committed while the run goes on is not what ran.
  const GitState git = ReadGitState();
  const ExperimentSpec& spec = checked.spec;
  const std::unique_ptr<PlannedExperiment>& plan = checked.plan;
  const auto& ids = plan->TrialIds();
  const bool sharded = options.shard.count > 1;
  const fs::path exp_dir = fs::path(options.out_root) / spec.id;
  const fs::path dir = sharded ? exp_dir / options.shard.DirName() : exp_dir;
  // Shards lock their own folders, so the shards of one experiment still run in parallel.
  PB_ASSIGN_OR_RETURN(std::unique_ptr<FolderLock> lock, FolderLock::Acquire(dir));
  const TrialStore store((dir / "trials").string());
  const ArtifactStore artifacts((dir / "artifacts").string());
  if (!options.resume) PB_RETURN_IF_ERROR(store.Clear());
  if (!options.resume) PB_RETURN_IF_ERROR(artifacts.Clear());
  PB_RETURN_IF_ERROR(artifacts.RemoveStaging());  // trials a killed run left in flight
  // Temp files of killed runs: this folder is ours (locked); the cache may be shared across hosts.
  RemoveStaleTempFiles(dir, false, std::chrono::seconds(0));
  RemoveStaleTempFiles(dir / "trials", false, std::chrono::seconds(0));
  if (!options.cache_dir.empty()) RemoveStaleTempFiles(options.cache_dir, true, std::chrono::minutes(10));
  if (!sharded) PB_RETURN_IF_ERROR(RemoveReportFiles(exp_dir));  // rewritten when the run completes
  if (options.resume) RecordEarlierDataFiles(dir / "run.json");

  const std::vector<size_t> indices = ShardIndices(ids.size(), options.shard);
  std::vector<std::string> shard_ids;
  for (size_t i : indices) shard_ids.push_back(ids[i]);
  PB_RETURN_IF_ERROR(WriteFileAtomic((dir / "run.json").string(), RunManifestJson(ManifestOf(spec, options.shard, shard_ids, git, false))));

  const std::string started = UtcNowIso8601();
  PB_ASSIGN_OR_RETURN(ExecuteResult executed, Execute(spec, *plan, indices, store, artifacts, options));
  PB_RETURN_IF_ERROR(artifacts.RemoveStaging());  // empty: every trial that ran moved its folder in place

  RunOutcome outcome;
  outcome.experiment_id = spec.id;
  outcome.dir = dir.string();
  outcome.planned = indices.size();
  outcome.computed = executed.computed;
  outcome.resumed = executed.resumed;
  outcome.stale = executed.stale;
  outcome.interrupted = executed.interrupted;
  std::vector<reports::ResultRow> rows;
  for (size_t i : indices) {
    rows.insert(rows.end(), executed.rows_by_index[i].begin(), executed.rows_by_index[i].end());
  }
  SetRowCounts(rows, &outcome);
  if (executed.interrupted) {  // finished trials are stored; --resume continues
    PB_RETURN_IF_ERROR(WriteFileAtomic((dir / "run.json").string(),
                                       RunManifestJson(ManifestOf(spec, options.shard, shard_ids, git, false))));
    return outcome;
  }
  PB_RETURN_IF_ERROR(WriteFileAtomic((dir / "run.json").string(), RunManifestJson(ManifestOf(spec, options.shard, shard_ids, git, true))));
  if (sharded) return outcome;  // `perceptbench merge` writes the report

  RunContext context{started, UtcNowIso8601(), options.threads, options.command_line, executed.renderer_description};
  context.git = git;
  context.cache_dir = options.cache_dir;
  context.cache_hits = executed.cache_hits;
  context.cache_misses = executed.cache_misses;
  PB_RETURN_IF_ERROR(WithFirstFailure(WriteExperimentOutputs(spec, *plan, rows, context, exp_dir.string()), rows));
  outcome.report_written = true;
  return outcome;
}

namespace {

// A shard folder a merge found, with its manifest.
struct FoundShard {
  fs::path dir;
  RunManifest manifest;
};

// The shard folders (shard_*/run.json) under `inputs` (output roots, experiment folders or shard
// folders), by experiment id.
Result<std::map<std::string, std::vector<FoundShard>>> FindShards(const std::vector<std::string>& inputs) {
  std::map<std::string, std::vector<FoundShard>> by_id;
  auto consider = [&](const fs::path& d) -> Status {
    const fs::path path = d / "run.json";
    if (!fs::exists(path) || d.filename().string().rfind("shard_", 0) != 0) return Status::Ok();
    PB_ASSIGN_OR_RETURN(std::string text, ReadFile(path.string()));
    PB_ASSIGN_OR_RETURN(RunManifest manifest, ParseRunManifest(text, path.string()));
    by_id[manifest.id].push_back({d, std::move(manifest)});
    return Status::Ok();
  };
  for (const auto& input : inputs) {
    if (!fs::is_directory(input)) return NotFound(input + ": not a directory");
    PB_RETURN_IF_ERROR(consider(input));
    for (const auto& e : fs::recursive_directory_iterator(input)) {
      if (e.is_directory() && e.path().filename() != "trials") PB_RETURN_IF_ERROR(consider(e.path()));
    }
  }
  if (by_id.empty()) return NotFound("merge: no shard folders (shard_I_of_N/run.json) under the given paths");
  return by_id;
}

// What the shards of one experiment must share, key -> value as JSON text.
std::vector<std::pair<const char*, std::string>> SharedKeys(const RunManifest& m) {
  return {{"size", json(m.size).dump()},       {"config_hash", json(m.config_hash).dump()},
          {"git_commit", json(m.git_commit).dump()}, {"seed", json(m.seed).dump()},
          {"quick", json(m.quick).dump()},     {"spec_file", json(m.spec_file).dump()}};
}

// `shards` are shards 0..N-1 of experiment `id`, each once, all complete and of one configuration
// (size, config hash, commit, seed, spec file).
Status CheckShardSet(const std::string& id, const std::vector<FoundShard>& shards) {
  const RunManifest& first = shards.front().manifest;
  const auto first_keys = SharedKeys(first);
  std::map<int, fs::path> seen;
  for (const auto& [dir, m] : shards) {
    const auto keys = SharedKeys(m);
    for (size_t k = 0; k < keys.size(); ++k) {
      if (keys[k].second != first_keys[k].second) {
        return InvalidInput("merge: " + id + ": " + dir.string() + " has " + keys[k].first + " " + keys[k].second +
                            ", but " + shards.front().dir.string() + " has " + first_keys[k].second);
      }
    }
    if (m.shard_count != first.shard_count) {
      return InvalidInput("merge: " + id + ": shards split " + std::to_string(first.shard_count) + " and " +
                          std::to_string(m.shard_count) + " ways");
    }
    if (!m.complete) return InvalidInput("merge: " + id + ": " + dir.string() + " is not complete (run it with --resume)");
    if (!seen.emplace(m.shard_index, dir).second) {
      return InvalidInput("merge: " + id + ": shard " + std::to_string(m.shard_index) + "/" +
                          std::to_string(first.shard_count) + " appears twice: " + seen[m.shard_index].string() +
                          " and " + dir.string());
    }
  }
  for (int i = 0; i < first.shard_count; ++i) {
    if (!seen.count(i)) {
      return InvalidInput("merge: " + id + ": shard " + std::to_string(i) + "/" + std::to_string(first.shard_count) +
                          " is missing");
    }
  }
  return Status::Ok();
}

// The rows of every planned trial (`ids`, in plan order) from the one shard that holds it; `owner`
// receives each trial's shard folder.
Result<std::vector<reports::ResultRow>> ShardRows(const std::string& id, const std::vector<FoundShard>& shards,
                                                 const std::vector<std::string>& ids, const std::string& config_hash,
                                                 std::map<std::string, fs::path>* owner) {
  for (const auto& [dir, m] : shards) {
    for (const auto& tid : m.trial_ids) {
      if (!owner->emplace(tid, dir).second) return InvalidInput("merge: " + id + ": trial '" + tid + "' is in two shards");
    }
  }
  std::vector<reports::ResultRow> rows;
  for (const auto& tid : ids) {
    auto it = owner->find(tid);
    if (it == owner->end()) return InvalidInput("merge: " + id + ": trial '" + tid + "' is missing from every shard");
    PB_ASSIGN_OR_RETURN(auto stored, TrialStore((it->second / "trials").string()).Read(tid));
    if (!stored || stored->config_hash != config_hash) {
      return InvalidInput("merge: " + id + ": trial '" + tid + "' has no result in " + it->second.string());
    }
    rows.insert(rows.end(), stored->rows.begin(), stored->rows.end());
  }
  if (owner->size() != ids.size()) return InvalidInput("merge: " + id + ": shards hold trials the plan does not have");
  return rows;
}

// Merges the shards of experiment `id` into <out_root>/<id>/.
Result<RunOutcome> MergeExperiment(const std::string& id, const std::vector<FoundShard>& shards,
                                   const FamilyRegistry& families, const std::string& out_root,
                                   const std::string& command_line) {
  PB_RETURN_IF_ERROR(CheckShardSet(id, shards));
  const RunManifest& first = shards.front().manifest;
  const std::optional<RunSize> size = ParseRunSize(first.size);  // ParseRunManifest checked the name
  PB_ASSIGN_OR_RETURN(ExperimentSpec spec, LoadExperimentSpec(first.spec_file, size.value_or(RunSize::kFull), first.seed));
  if (spec.config_hash != first.config_hash) {
    return InvalidInput("merge: " + id + ": " + spec.file + " changed since the shards ran (config hash differs)");
  }
  PB_ASSIGN_OR_RETURN(std::unique_ptr<PlannedExperiment> plan, families.Plan(spec));
  const auto& ids = plan->TrialIds();
  std::map<std::string, fs::path> owner;
  PB_ASSIGN_OR_RETURN(const std::vector<reports::ResultRow> rows, ShardRows(id, shards, ids, spec.config_hash, &owner));
  ResetDataFileLog();  // summary.json reports the data files the shards read
  for (const auto& shard : shards) {
    for (const auto& path : shard.manifest.data_files) RecordDataFileRead(path);
  }
  const fs::path exp_dir = fs::path(out_root) / id;
  PB_ASSIGN_OR_RETURN(std::unique_ptr<FolderLock> lock, FolderLock::Acquire(exp_dir));
  const ArtifactStore artifacts((exp_dir / "artifacts").string());  // the shards' folders, copied
  PB_RETURN_IF_ERROR(artifacts.Clear());
  for (const auto& tid : ids) {
    PB_RETURN_IF_ERROR(artifacts.Import(ArtifactStore((owner.at(tid) / "artifacts").string()), tid));
  }
  RunContext context{UtcNowIso8601(), UtcNowIso8601(), 0, command_line, ""};
  context.merged_shards = first.shard_count;
  PB_RETURN_IF_ERROR(WithFirstFailure(WriteExperimentOutputs(spec, *plan, rows, context, exp_dir.string()), rows));
  RunOutcome o;
  o.experiment_id = id;
  o.dir = exp_dir.string();
  o.planned = ids.size();
  o.resumed = ids.size();
  SetRowCounts(rows, &o);
  o.report_written = true;
  return o;
}

}  // namespace

Result<std::vector<RunOutcome>> MergeShards(const std::vector<std::string>& inputs, const FamilyRegistry& families,
                                            const std::string& out_root, const std::string& command_line) {
  PB_RETURN_IF_ERROR(CheckOutRoot(out_root));
  PB_ASSIGN_OR_RETURN(const auto by_id, FindShards(inputs));
  std::vector<RunOutcome> outcomes;
  for (const auto& [id, shards] : by_id) {
    PB_ASSIGN_OR_RETURN(RunOutcome o, MergeExperiment(id, shards, families, out_root, command_line));
    outcomes.push_back(std::move(o));
  }
  return outcomes;
}

Status WriteIndex(const std::string& out_root, const std::string& history_csv) {
  reports::ReadOptions read;
  read.read_rows = false;
  PB_ASSIGN_OR_RETURN(std::vector<reports::ExperimentReport> all, reports::ReadExperimentTree(out_root, read));
  std::vector<reports::HistoryRow> history;
  if (!history_csv.empty()) {
    auto rows = reports::ReadHistoryCsv(history_csv);
    if (rows.ok()) {
      history = std::move(rows).value();
    } else if (rows.status().code() != StatusCode::kNotFound) {
      return rows.status();
    }
  }
  return reports::WriteIndexHtml(out_root, all, history);
}

}  // namespace perceptbench::experiments
