#include "experiments/runner/worker_context.h"

#include "renderers/osmesa/osmesa_renderer.h"

namespace perceptbench::experiments {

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

}  // namespace perceptbench::experiments
