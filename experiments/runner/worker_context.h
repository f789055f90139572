// Per-thread resources of a run: the thread's own renderer (a GL context is bound to one thread)
// and its uploaded meshes. Created lazily so families that do not render never open a context.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "datasets/core/status.h"
#include "renderers/renderer.h"

namespace perceptbench::experiments {

class WorkerContext {
 public:
  explicit WorkerContext(int worker_index) : worker_index_(worker_index) {}
  WorkerContext(const WorkerContext&) = delete;
  WorkerContext& operator=(const WorkerContext&) = delete;

  int worker_index() const { return worker_index_; }
  /// This thread's renderer (OSMesa), created on first use. Must be called from the owning thread.
  Result<Renderer*> GetRenderer();
  /// The renderer if GetRenderer() created one, else nullptr (for provenance).
  Renderer* RendererIfCreated() const { return renderer_.get(); }
  /// Uploads `mesh` once per renderer under `key` (e.g. a model id) and returns its handle.
  Result<MeshHandle> UploadOnce(const std::string& key, const Mesh& mesh);

 private:
  int worker_index_;
  std::unique_ptr<Renderer> renderer_;
  std::map<std::string, MeshHandle> uploaded_;
};

}  // namespace perceptbench::experiments
