#include "datasets/cache/cache_key.h"

#include <cstdio>
#include <cstring>

#include "datasets/core/sha256.h"

namespace perceptbench {
namespace {

template <typename T>
void AppendRaw(std::string* out, const T* data, size_t count) {
  out->append(reinterpret_cast<const char*>(data), sizeof(T) * count);  // little-endian hosts only
}

void AppendCount(std::string* out, uint64_t n) { AppendRaw(out, &n, 1); }

void AppendNumber(std::string* out, double v) {
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.17g ", v);
  out->append(buf);
}

void AppendPose(std::string* out, const Pose& T) {
  const Eigen::Matrix4d M = T.matrix();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) AppendNumber(out, M(r, c));
}

}  // namespace

std::string CacheKey::Hex() const {
  Sha256Builder b;
  b.Add(std::string_view("perceptbench.cache_key.v1"));
  b.Add(static_cast<long long>(model_digests.size()));
  for (const auto& d : model_digests) b.Add(d);
  b.Add(render_params);
  b.Add(sensor_params);
  b.Add(std::to_string(seed));
  b.Add(renderer_version);
  b.Add(static_cast<long long>(extra.size()));
  for (const auto& [k, v] : extra) {
    b.Add(k);
    b.Add(v);
  }
  return b.Hex();
}

Result<std::string> ModelFileDigest(const std::string& path) { return Sha256File(path); }

std::string MeshDigest(const Mesh& mesh) {
  std::string bytes = "perceptbench.mesh.v1";
  AppendCount(&bytes, mesh.vertices.size());
  for (const auto& v : mesh.vertices) AppendRaw(&bytes, v.data(), 3);
  AppendCount(&bytes, mesh.triangles.size());
  for (const auto& t : mesh.triangles) AppendRaw(&bytes, t.data(), 3);
  AppendCount(&bytes, mesh.normals.size());
  for (const auto& n : mesh.normals) AppendRaw(&bytes, n.data(), 3);
  AppendCount(&bytes, mesh.colors.size());
  for (const auto& c : mesh.colors) AppendRaw(&bytes, c.data(), 3);
  AppendCount(&bytes, mesh.uvs.size());
  for (const auto& uv : mesh.uvs) AppendRaw(&bytes, uv.data(), 2);
  if (mesh.texture) {
    const int32_t dims[3] = {mesh.texture->width, mesh.texture->height, mesh.texture->channels};
    AppendRaw(&bytes, dims, 3);
    AppendCount(&bytes, mesh.texture->data.size());
    AppendRaw(&bytes, mesh.texture->data.data(), mesh.texture->data.size());
  } else {
    AppendCount(&bytes, 0);
  }
  return Sha256Hex(bytes);
}

std::string CanonicalRenderRequest(const CameraIntrinsics& k, const Pose& T_world_cam,
                                   const std::vector<CanonicalRenderItem>& items, const RenderOptions& o) {
  std::string s = "render.v1 intrinsics ";
  AppendNumber(&s, k.width);
  AppendNumber(&s, k.height);
  AppendNumber(&s, k.fx);
  AppendNumber(&s, k.fy);
  AppendNumber(&s, k.cx);
  AppendNumber(&s, k.cy);
  s += "T_world_cam ";
  AppendPose(&s, T_world_cam);
  s += "items " + std::to_string(items.size()) + " ";
  for (const auto& it : items) {
    s += it.model_digest + " " + std::to_string(it.instance_id) + " ";
    AppendPose(&s, it.T_world_obj);
  }
  s += "options rgb=" + std::to_string(o.rgb) + " mask=" + std::to_string(o.mask) +
       " normals=" + std::to_string(o.normals) + " z ";
  AppendNumber(&s, o.z_near_m);
  AppendNumber(&s, o.z_far_m);
  s += "bg ";
  for (int i = 0; i < 3; ++i) AppendNumber(&s, o.background_rgb[i]);
  s += "light ";
  for (int i = 0; i < 3; ++i) AppendNumber(&s, o.light_dir_cam[i]);
  s += "ambient ";
  AppendNumber(&s, o.ambient);
  // Fields added after render.v1 appear only when not at their defaults, so the keys of requests that
  // do not use them (and the cache entries under those keys) stay as they were.
  const RenderOptions defaults;
  if (o.light_rgb != defaults.light_rgb) {
    s += "light_rgb ";
    for (int i = 0; i < 3; ++i) AppendNumber(&s, o.light_rgb[i]);
  }
  if (o.texture_filter != defaults.texture_filter) s += "texture_filter=" + std::to_string(int(o.texture_filter)) + " ";
  if (o.max_anisotropy != defaults.max_anisotropy) {
    s += "max_anisotropy ";
    AppendNumber(&s, o.max_anisotropy);
  }
  return s;
}

}  // namespace perceptbench
