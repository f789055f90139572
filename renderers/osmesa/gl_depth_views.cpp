// Rasterizer::RenderDepthViews: many small depth-only views of one mesh (renderers/depth_views.h).
#include <algorithm>
#include <cstring>
#include <string>

#include "renderers/osmesa/gl_rasterizer.h"
#include "renderers/osmesa/gl_shaders.h"

namespace perceptbench::gl {
namespace {

// Widest atlas in pixels (or the GL's maximum when smaller). Not a measured optimum: 2048 makes the
// atlas of 1000 views of 64 x 48 near square (32 x 32 tiles, 2048 x 1536) and that of 1000 views of
// 16 x 12 eight rows of 128 tiles.
constexpr int kAtlasMaxWidthPx = 2048;
// Views per instanced draw: the uniform block holds one mat4 (64 bytes) per view, and 256 of them are
// 16 KB, the least GL_MAX_UNIFORM_BLOCK_SIZE a GL 3.3 implementation may have.
constexpr int kMaxInstancedViews = 256;

}  // namespace

Status Rasterizer::ValidateDepthViews(const CameraIntrinsics& k, const std::vector<Pose>& T_world_cams,
                                      MeshHandle mesh, const RenderOptions& options) const {
  const std::vector<RenderItem> items = {{mesh, Pose::Identity(), 1}};
  for (size_t i = 0; i < T_world_cams.size(); ++i) {
    PB_RETURN_IF_ERROR(ValidateRequest(k, T_world_cams[i], items, options)
                           .WithContext("RenderDepthViews: T_world_cams[" + std::to_string(i) + "]"));
  }
  return Status::Ok();
}

Result<const Rasterizer::Program*> Rasterizer::BeginDepthViews(const Eigen::Matrix4f& projection) {
  PB_ASSIGN_OR_RETURN(const Program* program, GetProgram(ProgramKey()));  // depth (and mask) only
  gl_.UseProgram(program->id);
  gl_.UniformMatrix4fv(program->u_proj, 1, GL_FALSE, projection.data());
  gl_.Uniform1ui(program->u_instance_id, 1);
  const GLenum buffers[4] = {GL_NONE, GL_COLOR_ATTACHMENT1, GL_NONE, GL_NONE};
  gl_.DrawBuffers(4, buffers);
  return program;
}

void Rasterizer::ClearDepthTargets() {
  const GLenum buffers[4] = {GL_NONE, GL_COLOR_ATTACHMENT1, GL_NONE, GL_NONE};
  gl_.DrawBuffers(4, buffers);
  const float zero4[4] = {0, 0, 0, 0};
  gl_.ClearBufferfv(GL_COLOR, 1, zero4);
  const float clear_depth = reversed_z_ ? 0.0f : 1.0f;
  gl_.ClearBufferfv(GL_DEPTH, 0, &clear_depth);
}

// The transform and the culling of DrawItems for one item at the identity.
void Rasterizer::DrawDepthView(const GpuMesh& m, const Program& program, const Pose& T_world_cam,
                               const ViewFrustum& frustum_cam) {
  last_stats_.triangles_total += m.index_count / 3;
  const Pose T_cam_obj_pose = T_world_cam.inverse() * Pose::Identity();
  const ViewFrustum frustum_model = frustum_cam.ToModelFrame(T_cam_obj_pose);
  if (config_.frustum_culling && frustum_model.Excludes(m.box)) return;
  const Eigen::Matrix4f Mf = T_cam_obj_pose.matrix().cast<float>();
  gl_.UniformMatrix4fv(program.u_cam_obj, 1, GL_FALSE, Mf.data());
  DrawMesh(m, frustum_model);
}

Status Rasterizer::DrawTiles(const CameraIntrinsics& k, const std::vector<Pose>& T_world_cams, size_t first,
                             size_t count, int columns, const GpuMesh& m, const RenderOptions& options) {
  PB_ASSIGN_OR_RETURN(const Program* program, BeginDepthViews(Projection(k, options, reversed_z_)));
  const ViewFrustum frustum_cam = MakeViewFrustum(k, options.z_near_m, options.z_far_m);
  gl_.Enable(GL_SCISSOR_TEST);  // a tile's fragments stay in the tile whatever the GL's guard band
  for (size_t j = 0; j < count; ++j) {
    const int x = int(j % columns) * k.width, y = int(j / columns) * k.height;
    gl_.Viewport(x, y, k.width, k.height);
    gl_.Scissor(x, y, k.width, k.height);
    DrawDepthView(m, *program, T_world_cams[first + j], frustum_cam);
  }
  gl_.Disable(GL_SCISSOR_TEST);
  return Status::Ok();
}

Result<const Rasterizer::InstancedProgram*> Rasterizer::GetInstancedProgram() {
  if (instanced_.id != 0) return &instanced_;
  const std::string defines =
      "#version 330 core\n#define SHADE 0\n#define MESH_NORMALS 0\n#define COLOR_MODE 0\n#define OUT_RGB 0\n"
      "#define OUT_NORMALS 0\n#define TINTED 0\n#define MAX_VIEWS " +
      std::to_string(kMaxInstancedViews) + "\n";
  InstancedProgram p;
  PB_ASSIGN_OR_RETURN(p.id, LinkProgram(defines, kInstancedDepthVertexShader, kFragmentShader));
  p.u_proj = gl_.GetUniformLocation(p.id, "u_proj");
  p.u_first = gl_.GetUniformLocation(p.id, "u_first");
  p.u_tiles = gl_.GetUniformLocation(p.id, "u_tiles");
  const GLuint block = gl_.GetUniformBlockIndex(p.id, "Views");
  if (block == GL_INVALID_INDEX) {
    gl_.DeleteProgram(p.id);
    return InternalError("instanced depth views: the shader has no uniform block 'Views'");
  }
  gl_.UniformBlockBinding(p.id, block, 0);
  gl_.GenBuffers(1, &p.ubo);
  gl_.BindBuffer(GL_UNIFORM_BUFFER, p.ubo);
  gl_.BufferData(GL_UNIFORM_BUFFER, kMaxInstancedViews * 16 * sizeof(float), nullptr, GL_DYNAMIC_DRAW);
  PB_RETURN_IF_ERROR(CheckGlError("compiling the instanced depth-view shader"));
  instanced_ = p;
  return &instanced_;
}

Status Rasterizer::DrawInstanced(const CameraIntrinsics& k, const std::vector<Pose>& T_world_cams, size_t first,
                                 size_t count, int columns, int rows, const GpuMesh& m,
                                 const RenderOptions& options) {
  PB_ASSIGN_OR_RETURN(const InstancedProgram* p, GetInstancedProgram());
  const GLenum buffers[4] = {GL_NONE, GL_COLOR_ATTACHMENT1, GL_NONE, GL_NONE};
  gl_.DrawBuffers(4, buffers);
  gl_.UseProgram(p->id);
  const Eigen::Matrix4f P = Projection(k, options, reversed_z_);
  gl_.UniformMatrix4fv(p->u_proj, 1, GL_FALSE, P.data());
  gl_.Uniform2i(p->u_tiles, columns, rows);
  for (int c = 0; c < 4; ++c) gl_.Enable(GL_CLIP_DISTANCE0 + c);
  gl_.BindBufferBase(GL_UNIFORM_BUFFER, 0, p->ubo);
  std::vector<float> views(size_t(kMaxInstancedViews) * 16);
  for (size_t j0 = 0; j0 < count; j0 += kMaxInstancedViews) {
    const size_t n = std::min(count - j0, size_t(kMaxInstancedViews));
    for (size_t j = 0; j < n; ++j) {
      const Eigen::Matrix4f Mf = (T_world_cams[first + j0 + j].inverse() * Pose::Identity()).matrix().cast<float>();
      std::memcpy(&views[j * 16], Mf.data(), 16 * sizeof(float));
    }
    gl_.BufferSubData(GL_UNIFORM_BUFFER, 0, GLsizeiptr(n * 16 * sizeof(float)), views.data());
    gl_.Uniform1i(p->u_first, GLint(j0));
    gl_.DrawElementsInstanced(GL_TRIANGLES, m.index_count, GL_UNSIGNED_INT, nullptr, GLsizei(n));
    last_stats_.triangles_total += int64_t(m.index_count / 3) * int64_t(n);
    last_stats_.triangles_submitted += int64_t(m.index_count / 3) * int64_t(n);
    last_stats_.draw_ranges += 1;
  }
  last_stats_.items_drawn += int(count);
  for (int c = 0; c < 4; ++c) gl_.Disable(GL_CLIP_DISTANCE0 + c);
  return Status::Ok();
}

Status Rasterizer::RenderDepthViews(const CameraIntrinsics& k, const std::vector<Pose>& T_world_cams,
                                    MeshHandle mesh, DepthViewsMethod method, const RenderOptions& options,
                                    std::vector<float>* depth) {
  PB_RETURN_IF_ERROR(ValidateDepthViews(k, T_world_cams, mesh, options));
  const GpuMesh& m = meshes_[mesh];
  const size_t pixels = size_t(k.width) * k.height, n = T_world_cams.size();
  depth->resize(n * pixels);
  last_stats_ = RenderStats();
  if (n == 0) return Status::Ok();
  gl_.BindVertexArray(m.vao);
  if (method == DepthViewsMethod::kOnePerDraw) {
    PB_RETURN_IF_ERROR(ResizeTargets(k.width, k.height));
    gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
    gl_.Viewport(0, 0, k.width, k.height);
    PB_ASSIGN_OR_RETURN(const Program* program, BeginDepthViews(Projection(k, options, reversed_z_)));
    const ViewFrustum frustum_cam = MakeViewFrustum(k, options.z_near_m, options.z_far_m);
    gl_.ReadBuffer(GL_COLOR_ATTACHMENT1);
    for (size_t i = 0; i < n; ++i) {
      ClearDepthTargets();
      DrawDepthView(m, *program, T_world_cams[i], frustum_cam);
      gl_.ReadPixels(0, 0, k.width, k.height, GL_RED, GL_FLOAT, depth->data() + i * pixels);
    }
    gl_.BindVertexArray(0);
    return CheckGlError("RenderDepthViews");
  }
  // Pages of columns x rows tiles (one page unless the views overflow the GL's largest target).
  const int columns = int(std::min<size_t>(n, size_t(std::max(1, std::min(kAtlasMaxWidthPx, max_width_) / k.width))));
  const size_t max_rows = size_t(std::max(1, max_height_ / k.height));
  const int rows = int(std::min(max_rows, (n + columns - 1) / columns));
  const size_t page = size_t(columns) * rows;
  const int W = columns * k.width, H = rows * k.height;
  PB_RETURN_IF_ERROR(ResizeTargets(W, H));
  gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
  atlas_scratch_.resize(size_t(W) * H);
  for (size_t first = 0; first < n; first += page) {
    const size_t count = std::min(page, n - first);
    gl_.Viewport(0, 0, W, H);
    ClearDepthTargets();
    if (method == DepthViewsMethod::kAtlas) {
      PB_RETURN_IF_ERROR(DrawTiles(k, T_world_cams, first, count, columns, m, options));
    } else {
      PB_RETURN_IF_ERROR(DrawInstanced(k, T_world_cams, first, count, columns, rows, m, options));
    }
    const int used_rows = int((count + columns - 1) / columns) * k.height;
    gl_.ReadBuffer(GL_COLOR_ATTACHMENT1);
    gl_.ReadPixels(0, 0, W, used_rows, GL_RED, GL_FLOAT, atlas_scratch_.data());
    for (size_t j = 0; j < count; ++j) {
      const size_t x = (j % columns) * k.width, y = (j / columns) * k.height;
      float* out = depth->data() + (first + j) * pixels;
      for (int v = 0; v < k.height; ++v) {
        std::memcpy(out + size_t(v) * k.width, &atlas_scratch_[(y + v) * W + x], k.width * sizeof(float));
      }
    }
  }
  gl_.BindVertexArray(0);
  return CheckGlError("RenderDepthViews");
}

}  // namespace perceptbench::gl

namespace perceptbench {

std::string DepthViewsMethodName(DepthViewsMethod method) {
  switch (method) {
    case DepthViewsMethod::kOnePerDraw:
      return "one_per_draw";
    case DepthViewsMethod::kAtlas:
      return "atlas";
    case DepthViewsMethod::kInstanced:
      return "instanced";
  }
  return "unknown";
}

}  // namespace perceptbench
