// Per-thread resources of a run: the thread's own renderer (a GL context is bound to one thread)
// and its uploaded meshes. Created lazily so families that do not render never open a context.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>

#include "datasets/core/status.h"
#include "datasets/core/stop_token.h"
#include "experiments/runner/library_output.h"
#include "renderers/renderer.h"

namespace perceptbench {
class ContentCache;  // datasets/cache/content_cache.h
}

namespace perceptbench::experiments {

class WorkerContext {
 public:
  /// `cache_dir` empty = no render cache; `cache_max_bytes` its size cap (0 = unbounded). `stop`: the
  /// run's stop request (default: never).
  explicit WorkerContext(int worker_index, std::string cache_dir = "", StopToken stop = StopToken(),
                         uint64_t cache_max_bytes = 0);
  ~WorkerContext();
  WorkerContext(const WorkerContext&) = delete;
  WorkerContext& operator=(const WorkerContext&) = delete;

  int worker_index() const { return worker_index_; }
  /// The run's stop request, for a trial's long loops (training, rendering many views): once it is
  /// set, a trial returns early with failed rows (their status Stopped()), which the runner does not
  /// store. Polling every view or sample keeps a stop within a fraction of a second.
  const StopToken& stop() const { return stop_; }
  /// This thread's renderer (OSMesa), created on first use. Must be called from the owning thread.
  Result<Renderer*> GetRenderer();
  /// The renderer if GetRenderer() created one, else nullptr (for provenance).
  Renderer* RendererIfCreated() const { return renderer_.get(); }
  /// Uploads `mesh` once per renderer under `key` (e.g. a model id) and returns its handle.
  Result<MeshHandle> UploadOnce(const std::string& key, const Mesh& mesh);
  /// Renders one mesh (uploaded once under `key`) at the model origin, through the content-addressed
  /// render cache when one is configured: key = sha256(mesh bytes, camera, pose, options, renderer
  /// description + harness version), entries verified on read (datasets/cache). Noise-free only:
  /// sensor noise is applied afterwards with the trial's seed.
  Result<RenderedView> RenderCached(const std::string& key, const Mesh& mesh, const CameraIntrinsics& intrinsics,
                                    const Pose& T_obj_cam, const RenderOptions& options);
  /// Render-cache hits and misses of this worker (0 without a cache).
  uint64_t cache_hits() const { return cache_hits_; }
  /// The render cache itself (null without one), for sources that cache their own frames
  /// (renderers/sequences/rendered_sequence.h). Owned by this context; used from the owning thread.
  ContentCache* render_cache() const { return cache_.get(); }
  uint64_t cache_misses() const { return cache_misses_; }

  /// The trial this context runs, set by the runner around each RunTrial: its planned id and the
  /// staging folder of its artifacts (experiments/runner/artifact_store.h). EndTrial stores the
  /// libraries' console output of the trial, if any was captured, as its artifact "log.txt"
  /// (experiments/runner/library_output.h).
  void BeginTrial(std::string trial_id, std::string artifact_staging_dir);
  void EndTrial();
  /// The id of the trial in flight as the runner planned it, with any protocol prefix
  /// ("max_epochs=10/model=cup_00"); `own_id` (the family's own id of the trial) outside a run.
  const std::string& TrialId(const std::string& own_id) const { return trial_id_.empty() ? own_id : trial_id_; }
  /// Writes `bytes` as the file `name` ([A-Za-z0-9._-]+) of the trial in flight's artifact folder,
  /// atomically; a second write of `name` replaces the first. Returns the path relative to the
  /// experiment folder ("artifacts/<trial folder>/<name>"), the value a row keeps in its artifact
  /// column (kit::RowSchema::Artifact). Unavailable outside a run (no trial in flight).
  Result<std::string> WriteArtifact(const std::string& name, std::string_view bytes);

 private:
  int worker_index_;
  StopToken stop_;
  std::unique_ptr<Renderer> renderer_;
  std::map<std::string, MeshHandle> uploaded_;
  std::map<std::string, std::string> mesh_digests_;
  std::unique_ptr<ContentCache> cache_;
  uint64_t cache_hits_ = 0, cache_misses_ = 0;
  std::string trial_id_, artifact_staging_dir_;
  TrialOutputMark output_mark_;
};

}  // namespace perceptbench::experiments
