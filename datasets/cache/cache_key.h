// Cache keys for rendered data (reference/reliability.md G6): SHA-256 over everything that can change
// the output, so a changed input never reuses a stale entry.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "datasets/core/camera.h"
#include "datasets/core/rendered_view.h"
#include "datasets/core/status.h"
#include "datasets/mesh.h"

namespace perceptbench {

/// Everything a cached render depends on. Fields are hashed in a fixed order, each length-prefixed
/// (Sha256Builder), under a schema tag; changing any byte of any field changes the key.
struct CacheKey {
  /// SHA-256 hex of each model's source: ModelFileDigest (file bytes) or MeshDigest (canonical mesh
  /// bytes), in the order the render uses them.
  std::vector<std::string> model_digests;
  /// Canonical text of the render request (camera, poses, options), e.g. CanonicalRenderRequest().
  std::string render_params;
  /// Canonical text of the sensor model parameters; empty for noise-free renders.
  std::string sensor_params;
  uint64_t seed = 0;  // the sensor model's stream seed (0 when noise-free)
  /// Renderer identity and version, e.g. "osmesa/1 " + Renderer::Description() + " pb " + PB_VERSION.
  std::string renderer_version;
  /// Free-form extra inputs (e.g. {"view_sampling", "..."}), hashed in the given order.
  std::vector<std::pair<std::string, std::string>> extra;

  /// Lower-case 64-digit hex SHA-256 of all fields.
  std::string Hex() const;
};

/// SHA-256 hex of a model file's bytes (NotFound / IoError naming the file).
Result<std::string> ModelFileDigest(const std::string& path);
/// SHA-256 hex of a mesh's canonical bytes: counts, then the raw little-endian vertex, triangle,
/// normal, colour and uv arrays and the texture pixels. Bit-exact: any changed coordinate changes it.
std::string MeshDigest(const Mesh& mesh);

/// One rendered object in CanonicalRenderRequest: the model's digest and its pose.
struct CanonicalRenderItem {
  std::string model_digest;
  Pose T_world_obj = Pose::Identity();
  uint16_t instance_id = 1;
};

/// Canonical text of a render request: intrinsics, camera pose, items and every RenderOptions field,
/// numbers printed with 17 significant digits (exact for doubles).
std::string CanonicalRenderRequest(const CameraIntrinsics& intrinsics, const Pose& T_world_cam,
                                   const std::vector<CanonicalRenderItem>& items, const RenderOptions& options);

}  // namespace perceptbench
