#include "experiments/runner/worker_context.h"

#include "build_info.h"
#include "datasets/cache/cache_key.h"
#include "datasets/cache/content_cache.h"
#include "datasets/cache/view_codec.h"
#include "experiments/runner/artifact_store.h"
#include "renderers/osmesa/osmesa_renderer.h"

namespace perceptbench::experiments {

WorkerContext::WorkerContext(int worker_index, std::string cache_dir, StopToken stop, uint64_t cache_max_bytes)
    : worker_index_(worker_index), stop_(stop) {
  if (!cache_dir.empty()) cache_ = std::make_unique<ContentCache>(std::move(cache_dir), cache_max_bytes);
}

WorkerContext::~WorkerContext() = default;

Result<RenderedView> WorkerContext::RenderCached(const std::string& key, const Mesh& mesh,
                                                 const CameraIntrinsics& intrinsics, const Pose& T_obj_cam,
                                                 const RenderOptions& options) {
  PB_ASSIGN_OR_RETURN(MeshHandle handle, UploadOnce(key, mesh));
  PB_ASSIGN_OR_RETURN(Renderer * renderer, GetRenderer());
  const std::vector<RenderItem> items = {RenderItem{handle, Pose::Identity(), 1}};
  if (!cache_) return renderer->Render(intrinsics, T_obj_cam, items, options);
  auto digest = mesh_digests_.find(key);
  if (digest == mesh_digests_.end()) digest = mesh_digests_.emplace(key, MeshDigest(mesh)).first;
  CacheKey cache_key;
  cache_key.model_digests = {digest->second};
  cache_key.render_params = CanonicalRenderRequest(intrinsics, T_obj_cam, {{digest->second, Pose::Identity(), 1}}, options);
  cache_key.renderer_version = renderer->Description() + "; perceptbench " PB_VERSION;
  const std::string hex = cache_key.Hex();
  PB_ASSIGN_OR_RETURN(std::optional<std::string> bytes, cache_->Get(hex));
  if (bytes) {
    auto view = DeserializeRenderedView(*bytes);
    if (view.ok()) {
      ++cache_hits_;
      return view;
    }
  }
  ++cache_misses_;
  PB_ASSIGN_OR_RETURN(RenderedView view, renderer->Render(intrinsics, T_obj_cam, items, options));
  PB_RETURN_IF_ERROR(cache_->Put(hex, SerializeRenderedView(view)));
  return view;
}

Result<Renderer*> WorkerContext::GetRenderer() {
  if (!renderer_) {
    PB_ASSIGN_OR_RETURN(renderer_, CreateOsmesaRenderer());
  }
  return renderer_.get();
}

Result<MeshHandle> WorkerContext::UploadOnce(const std::string& key, const Mesh& mesh) {
  auto it = uploaded_.find(key);
  if (it != uploaded_.end()) return it->second;
  PB_ASSIGN_OR_RETURN(Renderer * renderer, GetRenderer());
  PB_ASSIGN_OR_RETURN(MeshHandle handle, renderer->Upload(mesh));
  uploaded_.emplace(key, handle);
  return handle;
}

void WorkerContext::BeginTrial(std::string trial_id, std::string artifact_staging_dir) {
  trial_id_ = std::move(trial_id);
  artifact_staging_dir_ = std::move(artifact_staging_dir);
  output_mark_ = BeginTrialOutput();
}

void WorkerContext::EndTrial() {
  const std::string log = EndTrialOutput(output_mark_);
  output_mark_ = TrialOutputMark();
  // A log that cannot be written is lost, not a failure of the trial: its rows are already final.
  if (!log.empty() && !trial_id_.empty()) (void)WriteArtifactFile(artifact_staging_dir_, "log.txt", log);
  trial_id_.clear();
  artifact_staging_dir_.clear();
}

Result<std::string> WorkerContext::WriteArtifact(const std::string& name, std::string_view bytes) {
  if (trial_id_.empty()) return Unavailable("artifact '" + name + "': no trial in flight (artifacts are written in runs)");
  PB_RETURN_IF_ERROR(WriteArtifactFile(artifact_staging_dir_, name, bytes));
  return ArtifactStore::RelativeFolder(trial_id_) + "/" + name;
}

}  // namespace perceptbench::experiments
