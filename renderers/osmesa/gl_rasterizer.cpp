#include "renderers/osmesa/gl_rasterizer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "renderers/osmesa/gl_shaders.h"

namespace perceptbench::gl {
namespace {

// Vertex layout: position (3), normal (3), colour (3), uv (2) floats, interleaved.
constexpr int kFloatsPerVertex = 11;

// Flat albedo of meshes without colours or texture.
constexpr float kDefaultGrey = 0.8f;

bool IsFinitePose(const Pose& T) { return T.matrix().allFinite(); }

}  // namespace

Result<std::unique_ptr<Rasterizer>> Rasterizer::Create(const Functions& functions, const Config& config) {
  std::unique_ptr<Rasterizer> r(new Rasterizer(functions, config));
  PB_RETURN_IF_ERROR(r->Init());
  return r;
}

Status Rasterizer::CheckGlError(const char* where) const {
  GLenum first = GL_NO_ERROR;
  for (GLenum e = gl_.GetError(); e != GL_NO_ERROR; e = gl_.GetError()) {
    if (first == GL_NO_ERROR) first = e;
  }
  if (first == GL_NO_ERROR) return Status::Ok();
  const std::string message = std::string("OpenGL error ") + ErrorName(first) + " in " + where;
  return first == GL_OUT_OF_MEMORY ? Unavailable(message) : InternalError(message);
}

Status Rasterizer::Init() {
  const auto* renderer = reinterpret_cast<const char*>(gl_.GetString(GL_RENDERER));
  const auto* version = reinterpret_cast<const char*>(gl_.GetString(GL_VERSION));
  if (renderer == nullptr || version == nullptr) return Unavailable("glGetString failed (no current GL context)");
  gl_strings_ = std::string(renderer) + ", " + version;
  GLint major = 0, minor = 0;
  gl_.GetIntegerv(GL_MAJOR_VERSION, &major);
  gl_.GetIntegerv(GL_MINOR_VERSION, &minor);
  if (major * 10 + minor < 33) return Unavailable("OpenGL 3.3 core required, context has " + std::string(version));
  GLint viewport[2] = {0, 0}, renderbuffer = 0;
  gl_.GetIntegerv(GL_MAX_VIEWPORT_DIMS, viewport);
  gl_.GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &renderbuffer);
  max_width_ = std::min(viewport[0], renderbuffer);
  max_height_ = std::min(viewport[1], renderbuffer);
  if (max_width_ <= 0 || max_height_ <= 0) return Unavailable("GL reports no usable viewport size");
  // glClipControl is core in 4.5; a stub pointer may exist on older contexts, so check the version.
  reversed_z_ = gl_.ClipControl != nullptr && major * 10 + minor >= 45;
  max_anisotropy_ = QueryMaxAnisotropy(gl_, major * 10 + minor);

  gl_.GenFramebuffers(1, &fbo_);
  gl_.GenRenderbuffers(4, color_rb_);
  gl_.GenRenderbuffers(1, &depth_rb_);
  if (config_.cull_back_faces) {
    // Mesh triangles are counter-clockwise seen from outside; the projection flips y (image rows
    // top-down on GL rows bottom-up), so outside faces are clockwise in window space, i.e. GL's
    // "back" faces with the default glFrontFace(GL_CCW): cull GL's front faces.
    gl_.Enable(GL_CULL_FACE);
    gl_.CullFace(GL_FRONT);
  } else {
    gl_.Disable(GL_CULL_FACE);  // two-sided: open meshes and inward faces still occlude
  }
  gl_.Enable(GL_DEPTH_TEST);
  gl_.DepthMask(GL_TRUE);
  if (reversed_z_) {
    gl_.ClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
    gl_.DepthFunc(GL_GREATER);
  } else {
    gl_.DepthFunc(GL_LESS);
  }
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  PB_RETURN_IF_ERROR(CheckGlError("renderer initialisation"));
  // Compile the most common variant now so a broken driver fails at creation, not mid-run.
  ProgramKey key;
  key.rgb = true;
  key.color_mode = 1;
  key.has_normals = true;
  return GetProgram(key).status();
}

Result<unsigned> Rasterizer::LinkProgram(const std::string& defines, const char* vertex_body,
                                         const char* fragment_body) {
  auto compile = [&](GLenum type, const char* body, GLuint* out) -> Status {
    const GLuint shader = gl_.CreateShader(type);
    const char* sources[2] = {defines.c_str(), body};
    gl_.ShaderSource(shader, 2, sources, nullptr);
    gl_.CompileShader(shader);
    GLint ok = 0;
    gl_.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      char log[2048] = {0};
      gl_.GetShaderInfoLog(shader, sizeof(log) - 1, nullptr, log);
      gl_.DeleteShader(shader);
      return InternalError(std::string("shader compilation failed: ") + log);
    }
    *out = shader;
    return Status::Ok();
  };
  GLuint vs = 0, fs = 0;
  PB_RETURN_IF_ERROR(compile(GL_VERTEX_SHADER, vertex_body, &vs));
  const Status fs_status = compile(GL_FRAGMENT_SHADER, fragment_body, &fs);
  if (!fs_status.ok()) {
    gl_.DeleteShader(vs);
    return fs_status;
  }
  const GLuint id = gl_.CreateProgram();
  gl_.AttachShader(id, vs);
  gl_.AttachShader(id, fs);
  gl_.LinkProgram(id);
  gl_.DeleteShader(vs);
  gl_.DeleteShader(fs);
  GLint linked = 0;
  gl_.GetProgramiv(id, GL_LINK_STATUS, &linked);
  if (!linked) {
    char log[2048] = {0};
    gl_.GetProgramInfoLog(id, sizeof(log) - 1, nullptr, log);
    gl_.DeleteProgram(id);
    return InternalError(std::string("shader link failed: ") + log);
  }
  return unsigned(id);
}

Result<const Rasterizer::Program*> Rasterizer::GetProgram(ProgramKey key) {
  if (!key.rgb) key.color_mode = 0;
  if (!key.rgb) key.tinted = false;
  if (!key.rgb && !key.normals) key.has_normals = false;
  auto it = programs_.find(key.Packed());
  if (it != programs_.end()) return &it->second;
  const std::string defines = "#version 330 core\n#define SHADE " + std::to_string(int(key.rgb || key.normals)) +
                              "\n#define MESH_NORMALS " + std::to_string(int(key.has_normals)) +
                              "\n#define COLOR_MODE " + std::to_string(key.color_mode) +
                              "\n#define OUT_RGB " + std::to_string(int(key.rgb)) +
                              "\n#define OUT_NORMALS " + std::to_string(int(key.normals)) +
                              "\n#define TINTED " + std::to_string(int(key.tinted)) + "\n";
  Program p;
  PB_ASSIGN_OR_RETURN(p.id, LinkProgram(defines, kVertexShader, kFragmentShader));
  p.u_cam_obj = gl_.GetUniformLocation(p.id, "u_cam_obj");
  p.u_normal_cam_obj = gl_.GetUniformLocation(p.id, "u_normal_cam_obj");
  p.u_proj = gl_.GetUniformLocation(p.id, "u_proj");
  p.u_pixel_to_ray = gl_.GetUniformLocation(p.id, "u_pixel_to_ray");
  p.u_texture = gl_.GetUniformLocation(p.id, "u_texture");
  p.u_instance_id = gl_.GetUniformLocation(p.id, "u_instance_id");
  p.u_light_dir = gl_.GetUniformLocation(p.id, "u_light_dir_cam");
  p.u_ambient = gl_.GetUniformLocation(p.id, "u_ambient");
  p.u_flat_color = gl_.GetUniformLocation(p.id, "u_flat_color");
  p.u_light_rgb = gl_.GetUniformLocation(p.id, "u_light_rgb");
  PB_RETURN_IF_ERROR(CheckGlError("compiling shaders"));
  return &programs_.emplace(key.Packed(), p).first->second;
}

Rasterizer::~Rasterizer() {
  for (const GpuMesh& m : meshes_) {
    gl_.DeleteVertexArrays(1, &m.vao);
    gl_.DeleteBuffers(1, &m.vbo);
    gl_.DeleteBuffers(1, &m.ebo);
    if (m.texture != 0) gl_.DeleteTextures(1, &m.texture);
  }
  if (fbo_ != 0) gl_.DeleteFramebuffers(1, &fbo_);
  gl_.DeleteRenderbuffers(4, color_rb_);
  if (depth_rb_ != 0) gl_.DeleteRenderbuffers(1, &depth_rb_);
  for (const auto& [key, program] : programs_) gl_.DeleteProgram(program.id);
  if (instanced_.id != 0) gl_.DeleteProgram(instanced_.id);
  if (instanced_.ubo != 0) gl_.DeleteBuffers(1, &instanced_.ubo);
}

Status Rasterizer::ResizeTargets(int width, int height) {
  if (width == target_width_ && height == target_height_) return Status::Ok();
  const GLenum formats[4] = {GL_RGBA8, GL_R32F, GL_R16UI, GL_RGBA32F};
  gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
  for (int i = 0; i < 4; ++i) {
    gl_.BindRenderbuffer(GL_RENDERBUFFER, color_rb_[i]);
    gl_.RenderbufferStorage(GL_RENDERBUFFER, formats[i], width, height);
    gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + i, GL_RENDERBUFFER, color_rb_[i]);
  }
  gl_.BindRenderbuffer(GL_RENDERBUFFER, depth_rb_);
  gl_.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, width, height);
  gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_rb_);
  target_width_ = target_height_ = 0;
  PB_RETURN_IF_ERROR(CheckGlError("allocating render targets"));
  const GLenum status = gl_.CheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    return InternalError("framebuffer incomplete (status 0x" + std::to_string(status) + ") at " +
                         std::to_string(width) + "x" + std::to_string(height));
  }
  target_width_ = width;
  target_height_ = height;
  return Status::Ok();
}

Result<MeshHandle> Rasterizer::Upload(const Mesh& mesh) {
  PB_RETURN_IF_ERROR(mesh.Validate().WithContext("Upload"));
  GpuMesh g;
  g.has_normals = !mesh.normals.empty();
  const bool textured = mesh.texture != nullptr && !mesh.uvs.empty();
  if (textured) {
    const RgbImage& t = *mesh.texture;
    if (t.width <= 0 || t.height <= 0 || t.channels != 3 ||
        t.data.size() != size_t(t.width) * t.height * 3) {
      return InvalidInput("Upload: texture must be a non-empty 3-channel RGB image, got " +
                          std::to_string(t.width) + "x" + std::to_string(t.height) + "x" +
                          std::to_string(t.channels));
    }
    GLint max_texture = 0;
    gl_.GetIntegerv(GL_MAX_TEXTURE_SIZE, &max_texture);
    if (t.width > max_texture || t.height > max_texture) {
      return InvalidInput("Upload: texture " + std::to_string(t.width) + "x" + std::to_string(t.height) +
                          " exceeds GL_MAX_TEXTURE_SIZE " + std::to_string(max_texture));
    }
  }
  g.color_mode = textured ? 2 : (!mesh.colors.empty() ? 1 : 0);

  std::vector<float> vertices(mesh.vertices.size() * kFloatsPerVertex, 0.0f);
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    float* v = &vertices[i * kFloatsPerVertex];
    std::memcpy(v, mesh.vertices[i].data(), 3 * sizeof(float));
    if (g.has_normals) std::memcpy(v + 3, mesh.normals[i].data(), 3 * sizeof(float));
    if (!mesh.colors.empty()) std::memcpy(v + 6, mesh.colors[i].data(), 3 * sizeof(float));
    if (!mesh.uvs.empty()) std::memcpy(v + 9, mesh.uvs[i].data(), 2 * sizeof(float));
  }
  std::vector<GLuint> indices(mesh.triangles.size() * 3);
  for (size_t i = 0; i < mesh.triangles.size(); ++i) {
    for (int k = 0; k < 3; ++k) indices[i * 3 + k] = static_cast<GLuint>(mesh.triangles[i][k]);
  }
  g.index_count = static_cast<int>(indices.size());
  g.chunks = SplitIntoChunks(mesh);
  for (const MeshChunk& c : g.chunks) g.box.extend(c.box);

  gl_.GenVertexArrays(1, &g.vao);
  gl_.GenBuffers(1, &g.vbo);
  gl_.GenBuffers(1, &g.ebo);
  gl_.BindVertexArray(g.vao);
  gl_.BindBuffer(GL_ARRAY_BUFFER, g.vbo);
  gl_.BufferData(GL_ARRAY_BUFFER, vertices.size() * sizeof(float), vertices.data(), GL_STATIC_DRAW);
  gl_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ebo);
  gl_.BufferData(GL_ELEMENT_ARRAY_BUFFER, indices.size() * sizeof(GLuint), indices.data(), GL_STATIC_DRAW);
  const GLsizei stride = kFloatsPerVertex * sizeof(float);
  const int sizes[4] = {3, 3, 3, 2}, offsets[4] = {0, 3, 6, 9};
  for (int a = 0; a < 4; ++a) {
    gl_.EnableVertexAttribArray(a);
    gl_.VertexAttribPointer(a, sizes[a], GL_FLOAT, GL_FALSE, stride,
                            reinterpret_cast<const void*>(offsets[a] * sizeof(float)));
  }
  gl_.BindVertexArray(0);
  if (textured) {
    const RgbImage& t = *mesh.texture;
    gl_.GenTextures(1, &g.texture);
    gl_.BindTexture(GL_TEXTURE_2D, g.texture);
    // Image row 0 (top) goes to texture row t = 0; the shader samples t = 1 - v.
    gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, t.width, t.height, 0, GL_RGB, GL_UNSIGNED_BYTE, t.data.data());
    gl_.GenerateMipmap(GL_TEXTURE_2D);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    gl_.BindTexture(GL_TEXTURE_2D, 0);
  }
  const Status status = CheckGlError("Upload");
  if (!status.ok()) {
    gl_.DeleteVertexArrays(1, &g.vao);
    gl_.DeleteBuffers(1, &g.vbo);
    gl_.DeleteBuffers(1, &g.ebo);
    if (g.texture != 0) gl_.DeleteTextures(1, &g.texture);
    return status;
  }
  meshes_.push_back(g);
  return static_cast<MeshHandle>(meshes_.size() - 1);
}

Status Rasterizer::ValidateRequest(const CameraIntrinsics& k, const Pose& T_world_cam,
                                   const std::vector<RenderItem>& items, const RenderOptions& options) const {
  if (k.width <= 0 || k.height <= 0 || k.width > max_width_ || k.height > max_height_) {
    return InvalidInput("Render: intrinsics.width/height " + std::to_string(k.width) + "x" +
                        std::to_string(k.height) + " outside [1, " + std::to_string(max_width_) + "]x[1, " +
                        std::to_string(max_height_) + "]");
  }
  if (!(std::isfinite(k.fx) && std::isfinite(k.fy) && k.fx > 0 && k.fy > 0)) {
    return InvalidInput("Render: intrinsics.fx/fy must be finite and > 0");
  }
  if (!(std::isfinite(k.cx) && std::isfinite(k.cy))) return InvalidInput("Render: intrinsics.cx/cy not finite");
  if (!(options.z_near_m > 0 && options.z_far_m > options.z_near_m && std::isfinite(options.z_far_m))) {
    return InvalidInput("Render: options.z_near_m/z_far_m must satisfy 0 < z_near < z_far < inf");
  }
  if (!(options.ambient >= 0.0f && options.ambient <= 1.0f)) {
    return InvalidInput("Render: options.ambient must be in [0, 1]");
  }
  if (!options.light_dir_cam.allFinite() || options.light_dir_cam.norm() < 1e-6f) {
    return InvalidInput("Render: options.light_dir_cam must be a finite non-zero vector");
  }
  if (!options.light_rgb.allFinite() || options.light_rgb.minCoeff() < 0.0f) {
    return InvalidInput("Render: options.light_rgb must be finite and >= 0");
  }
  if (!(std::isfinite(options.max_anisotropy) && options.max_anisotropy >= 1.0f)) {
    return InvalidInput("Render: options.max_anisotropy must be finite and >= 1");
  }
  if (!IsFinitePose(T_world_cam)) return InvalidInput("Render: T_world_cam is not finite");
  for (size_t i = 0; i < items.size(); ++i) {
    if (items[i].mesh < 0 || items[i].mesh >= static_cast<int>(meshes_.size())) {
      return InvalidInput("Render: items[" + std::to_string(i) + "].mesh = " + std::to_string(items[i].mesh) +
                          " is not a handle of this renderer (" + std::to_string(meshes_.size()) +
                          " meshes uploaded)");
    }
    if (!IsFinitePose(items[i].T_world_obj)) {
      return InvalidInput("Render: items[" + std::to_string(i) + "].T_world_obj is not finite");
    }
  }
  return Status::Ok();
}

// Pixel (u, v) has its centre at integer coordinates (camera.h) and GL pixel j at window coordinate
// j + 0.5, so x_window = fx X / Z + cx + 0.5 (likewise y, with image row v on GL row v).
Eigen::Matrix4f Projection(const CameraIntrinsics& k, const RenderOptions& options, bool reversed_z) {
  const double W = k.width, H = k.height, n = options.z_near_m, f = options.z_far_m;
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  P(0, 0) = 2.0 * k.fx / W;
  P(0, 2) = 2.0 * (k.cx + 0.5) / W - 1.0;
  P(1, 1) = 2.0 * k.fy / H;
  P(1, 2) = 2.0 * (k.cy + 0.5) / H - 1.0;
  if (reversed_z) {  // depth 1 at z_near, 0 at z_far (glClipControl GL_ZERO_TO_ONE)
    P(2, 2) = -n / (f - n);
    P(2, 3) = n * f / (f - n);
  } else {  // NDC z -1 at z_near, +1 at z_far
    P(2, 2) = (f + n) / (f - n);
    P(2, 3) = -2.0 * f * n / (f - n);
  }
  P(3, 2) = 1.0;
  return P.cast<float>();
}

namespace {

// GL_EXT_texture_filter_anisotropic's token (core in GL 4.6 as GL_TEXTURE_MAX_ANISOTROPY).
constexpr GLenum kTextureMaxAnisotropy = 0x84FE;

}  // namespace

void Rasterizer::SetSampling(GpuMesh* m, const RenderOptions& options) {
  if (m->texture == 0) return;
  const bool trilinear = options.texture_filter == TextureFilter::kTrilinear;
  const float anisotropy = trilinear ? std::min(options.max_anisotropy, max_anisotropy_) : 1.0f;
  // State = filter * 1024 + anisotropy in 1/16 steps (Upload leaves trilinear, isotropic).
  const int state = int(options.texture_filter) * 1024 + int(std::lround(anisotropy * 16));
  const int uploaded = int(TextureFilter::kTrilinear) * 1024 + 16;
  if (state == (m->sampling < 0 ? uploaded : m->sampling)) return;
  const GLint min_filter = options.texture_filter == TextureFilter::kNearest    ? GL_NEAREST
                           : options.texture_filter == TextureFilter::kBilinear ? GL_LINEAR
                                                                                : GL_LINEAR_MIPMAP_LINEAR;
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, min_filter);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER,
                    options.texture_filter == TextureFilter::kNearest ? GL_NEAREST : GL_LINEAR);
  if (max_anisotropy_ > 1.0f) gl_.TexParameterf(GL_TEXTURE_2D, kTextureMaxAnisotropy, anisotropy);
  m->sampling = state;
}

Status Rasterizer::DrawItems(const CameraIntrinsics& k, const Pose& T_world_cam, const std::vector<RenderItem>& items,
                             const RenderOptions& options) {
  const GLenum buffers[4] = {options.rgb ? GLenum(GL_COLOR_ATTACHMENT0) : GLenum(GL_NONE), GL_COLOR_ATTACHMENT1,
                             options.mask ? GLenum(GL_COLOR_ATTACHMENT2) : GLenum(GL_NONE),
                             options.normals ? GLenum(GL_COLOR_ATTACHMENT3) : GLenum(GL_NONE)};
  gl_.DrawBuffers(4, buffers);
  const float zero4[4] = {0, 0, 0, 0};
  const GLuint zero_u[4] = {0, 0, 0, 0};
  const float background[4] = {options.background_rgb.x(), options.background_rgb.y(), options.background_rgb.z(),
                               1.0f};
  if (options.rgb) gl_.ClearBufferfv(GL_COLOR, 0, background);
  gl_.ClearBufferfv(GL_COLOR, 1, zero4);
  if (options.mask) gl_.ClearBufferuiv(GL_COLOR, 2, zero_u);
  if (options.normals) gl_.ClearBufferfv(GL_COLOR, 3, zero4);
  const float clear_depth = reversed_z_ ? 0.0f : 1.0f;
  gl_.ClearBufferfv(GL_DEPTH, 0, &clear_depth);

  const Eigen::Matrix4f Pf = Projection(k, options, reversed_z_);
  const Eigen::Vector3f light = options.light_dir_cam.normalized();
  const Pose T_cam_world = T_world_cam.inverse();
  const ViewFrustum frustum_cam = MakeViewFrustum(k, options.z_near_m, options.z_far_m);
  const Program* bound = nullptr;
  gl_.ActiveTexture(GL_TEXTURE0);
  last_stats_ = RenderStats();
  for (const RenderItem& item : items) {
    GpuMesh& m = meshes_[item.mesh];
    last_stats_.triangles_total += m.index_count / 3;
    const Pose T_cam_obj_pose = T_cam_world * item.T_world_obj;
    const ViewFrustum frustum_model = frustum_cam.ToModelFrame(T_cam_obj_pose);
    if (config_.frustum_culling && frustum_model.Excludes(m.box)) continue;
    ProgramKey key;
    key.color_mode = m.color_mode;
    key.has_normals = m.has_normals;
    key.rgb = options.rgb;
    key.normals = options.normals;
    key.tinted = options.rgb && options.light_rgb != Eigen::Vector3f::Ones();
    PB_ASSIGN_OR_RETURN(const Program* program, GetProgram(key));
    if (program != bound) {  // per-frame uniforms (uniform values live in the program object)
      bound = program;
      gl_.UseProgram(program->id);
      gl_.UniformMatrix4fv(program->u_proj, 1, GL_FALSE, Pf.data());
      gl_.Uniform4f(program->u_pixel_to_ray, float(1.0 / k.fx), float(1.0 / k.fy), float(k.cx + 0.5),
                    float(k.cy + 0.5));
      gl_.Uniform3f(program->u_light_dir, light.x(), light.y(), light.z());
      gl_.Uniform1f(program->u_ambient, options.ambient);
      gl_.Uniform3f(program->u_flat_color, kDefaultGrey, kDefaultGrey, kDefaultGrey);
      gl_.Uniform3f(program->u_light_rgb, options.light_rgb.x(), options.light_rgb.y(), options.light_rgb.z());
      gl_.Uniform1i(program->u_texture, 0);
    }
    const Eigen::Matrix4d T_cam_obj = T_cam_obj_pose.matrix();
    const Eigen::Matrix4f Mf = T_cam_obj.cast<float>();
    const Eigen::Matrix3f Nf = T_cam_obj.topLeftCorner<3, 3>().inverse().transpose().cast<float>();
    gl_.UniformMatrix4fv(program->u_cam_obj, 1, GL_FALSE, Mf.data());
    gl_.UniformMatrix3fv(program->u_normal_cam_obj, 1, GL_FALSE, Nf.data());
    gl_.Uniform1ui(program->u_instance_id, item.instance_id);
    gl_.BindTexture(GL_TEXTURE_2D, m.texture);
    if (options.rgb) SetSampling(&m, options);
    gl_.BindVertexArray(m.vao);
    DrawMesh(m, frustum_model);
  }
  gl_.BindVertexArray(0);
  gl_.BindTexture(GL_TEXTURE_2D, 0);
  return Status::Ok();
}

void Rasterizer::DrawMesh(const GpuMesh& m, const ViewFrustum& frustum_model) {
  if (!config_.frustum_culling || m.chunks.size() <= 1) {
    gl_.DrawElements(GL_TRIANGLES, m.index_count, GL_UNSIGNED_INT, nullptr);
    last_stats_.triangles_submitted += m.index_count / 3;
    last_stats_.items_drawn += m.index_count > 0 ? 1 : 0;
    last_stats_.draw_ranges += m.index_count > 0 ? 1 : 0;
    return;
  }
  const std::vector<TriangleRange> ranges = VisibleRanges(m.chunks, frustum_model);
  if (ranges.empty()) return;
  range_offsets_.clear();
  range_counts_.clear();
  for (const TriangleRange& r : ranges) {
    range_offsets_.push_back(reinterpret_cast<const void*>(size_t(r.first_triangle) * 3 * sizeof(GLuint)));
    range_counts_.push_back(GLsizei(r.triangle_count * 3));
    last_stats_.triangles_submitted += r.triangle_count;
  }
  // In index order, so depth-test ties resolve as in one draw of the whole mesh.
  gl_.MultiDrawElements(GL_TRIANGLES, range_counts_.data(), GL_UNSIGNED_INT, range_offsets_.data(),
                        GLsizei(ranges.size()));
  last_stats_.items_drawn += 1;
  last_stats_.draw_ranges += int(ranges.size());
}

Result<RenderedView> Rasterizer::Render(const CameraIntrinsics& k, const Pose& T_world_cam,
                                        const std::vector<RenderItem>& items, const RenderOptions& options) {
  PB_RETURN_IF_ERROR(ValidateRequest(k, T_world_cam, items, options));
  PB_RETURN_IF_ERROR(ResizeTargets(k.width, k.height));
  gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
  gl_.Viewport(0, 0, k.width, k.height);
  PB_RETURN_IF_ERROR(DrawItems(k, T_world_cam, items, options));
  RenderedView view = ReadBack(k, T_world_cam, options);
  PB_RETURN_IF_ERROR(CheckGlError("Render"));
  return view;
}

}  // namespace perceptbench::gl
