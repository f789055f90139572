#include "experiments/runner/artifact_store.h"

#include <fcntl.h>
#include <unistd.h>

#include <filesystem>

#include "datasets/core/atomic_file.h"
#include "datasets/core/sha256.h"

namespace perceptbench::experiments {
namespace fs = std::filesystem;
namespace {

constexpr size_t kMaxReadableChars = 80;

bool Allowed(char c, bool allow_equals) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-' || (allow_equals && c == '=');
}

// fsync of a folder after a rename in it, so the rename survives a crash (best effort, as in
// WriteFileAtomic: some file systems refuse directory fsync).
void SyncFolder(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

Status RemoveAll(const fs::path& p) {
  std::error_code ec;
  fs::remove_all(p, ec);
  if (ec) return IoError(p.string() + ": cannot remove: " + ec.message());
  return Status::Ok();
}

// Replaces `target` by the folder `staged` (one rename after removing the old folder).
Status Replace(const fs::path& staged, const fs::path& target) {
  PB_RETURN_IF_ERROR(RemoveAll(target));
  std::error_code ec;
  if (!fs::exists(staged, ec)) return Status::Ok();
  fs::create_directories(target.parent_path(), ec);
  fs::rename(staged, target, ec);
  if (ec) return IoError(target.string() + ": cannot move the trial's artifacts in place: " + ec.message());
  SyncFolder(target.parent_path());
  return Status::Ok();
}

}  // namespace

std::string ArtifactStore::FolderName(const std::string& trial_id) {
  std::string out;
  for (char c : trial_id) {
    if (out.size() == kMaxReadableChars) break;
    out += Allowed(c, true) ? c : '_';
  }
  return out + "-" + Sha256Hex(trial_id).substr(0, 8);
}

std::string ArtifactStore::RelativeFolder(const std::string& trial_id) { return "artifacts/" + FolderName(trial_id); }

std::string ArtifactStore::StagingFor(const std::string& trial_id) const {
  return (fs::path(dir_) / ".staging" / FolderName(trial_id)).string();
}

std::string ArtifactStore::FolderFor(const std::string& trial_id) const {
  return (fs::path(dir_) / FolderName(trial_id)).string();
}

Status ArtifactStore::Commit(const std::string& trial_id) const {
  return Replace(StagingFor(trial_id), FolderFor(trial_id));
}

Status ArtifactStore::Import(const ArtifactStore& from, const std::string& trial_id) const {
  const fs::path source = from.FolderFor(trial_id), staged = StagingFor(trial_id);
  PB_RETURN_IF_ERROR(RemoveAll(staged));
  std::error_code ec;
  if (fs::exists(source, ec)) {
    for (const auto& e : fs::directory_iterator(source, ec)) {
      if (!e.is_regular_file()) continue;
      PB_ASSIGN_OR_RETURN(std::string bytes, ReadFile(e.path().string()));
      PB_RETURN_IF_ERROR(WriteArtifactFile(staged.string(), e.path().filename().string(), bytes));
    }
    if (ec) return IoError(source.string() + ": cannot list: " + ec.message());
  }
  return Commit(trial_id);
}

Status ArtifactStore::RemoveStaging() const { return RemoveAll(fs::path(dir_) / ".staging"); }

Status ArtifactStore::Clear() const { return RemoveAll(dir_); }

Status WriteArtifactFile(const std::string& staging_dir, const std::string& name, std::string_view bytes) {
  bool ok = !name.empty() && name.front() != '.';
  for (char c : name) ok = ok && Allowed(c, false);
  if (!ok) return InvalidInput("artifact name '" + name + "': expected [A-Za-z0-9._-]+, not starting with '.'");
  return WriteFileAtomic((fs::path(staging_dir) / name).string(), bytes);
}

}  // namespace perceptbench::experiments
