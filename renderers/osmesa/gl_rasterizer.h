// GL 3.3 core rasterizer shared by the context backends (OSMesa today, EGL later). Internal to
// renderers/osmesa: the public entry point is CreateOsmesaRenderer() in osmesa_renderer.h.
//
// Every method requires the caller to have made the owning context current on this thread.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "renderers/osmesa/gl_functions.h"
#include "renderers/depth_views.h"
#include "renderers/osmesa/mesh_chunks.h"
#include "renderers/renderer.h"

namespace perceptbench::gl {

/// OpenCV camera frame -> GL clip space for `intrinsics` (image row v on GL row v; w_clip = z_cam),
/// depth [z_near, z_far] to NDC [-1, 1], or to [1, 0] when reversed_z (glClipControl GL_ZERO_TO_ONE).
Eigen::Matrix4f Projection(const CameraIntrinsics& intrinsics, const RenderOptions& options, bool reversed_z);

class Rasterizer {
 public:
  struct Config {
    bool cull_back_faces = false;  // see OsmesaOptions::cull_back_faces
    bool frustum_culling = true;   // see OsmesaOptions::frustum_culling
  };
  /// Compiles the shaders and queries limits. Requires a current GL >= 3.3 core context.
  static Result<std::unique_ptr<Rasterizer>> Create(const Functions& functions, const Config& config);
  /// Deletes every GL object. Requires the owning context to be current.
  ~Rasterizer();
  Rasterizer(const Rasterizer&) = delete;
  Rasterizer& operator=(const Rasterizer&) = delete;

  /// "GL_RENDERER, GL_VERSION", e.g. "llvmpipe (LLVM 15.0.6, 256 bits), 4.5 (Core Profile) Mesa 22.3.6".
  const std::string& gl_strings() const { return gl_strings_; }
  /// Largest render size in pixels (min of GL_MAX_VIEWPORT_DIMS and GL_MAX_RENDERBUFFER_SIZE).
  int max_width() const { return max_width_; }
  int max_height() const { return max_height_; }
  /// GL_MAX_TEXTURE_MAX_ANISOTROPY when the GL has GL_EXT_texture_filter_anisotropic (or GL 4.6), else 1.
  float max_anisotropy() const { return max_anisotropy_; }

  Result<MeshHandle> Upload(const Mesh& mesh);
  Result<RenderedView> Render(const CameraIntrinsics& intrinsics, const Pose& T_world_cam,
                              const std::vector<RenderItem>& items, const RenderOptions& options);
  /// What the last Render drew.
  const RenderStats& last_stats() const { return last_stats_; }
  /// DepthViewRenderer::RenderDepthViews (renderers/depth_views.h; gl_depth_views.cpp).
  Status RenderDepthViews(const CameraIntrinsics& intrinsics, const std::vector<Pose>& T_world_cams, MeshHandle mesh,
                          DepthViewsMethod method, const RenderOptions& options, std::vector<float>* depth);

 private:
  struct GpuMesh {
    unsigned vao = 0, vbo = 0, ebo = 0, texture = 0;
    int index_count = 0;
    bool has_normals = false;
    int color_mode = 0;  // 0 flat grey, 1 vertex colours, 2 texture
    int sampling = -1;   // the texture's current filter state (SamplingState), -1 = as uploaded
    std::vector<MeshChunk> chunks;  // runs of triangles in index order with their boxes (model frame)
    Eigen::AlignedBox3f box;        // of the whole mesh, model frame
  };
  // A shader variant: only the varyings a render needs are interpolated (llvmpipe's per-triangle
  // setup cost grows with them), e.g. depth + mask needs none.
  struct Program {
    unsigned id = 0;
    int u_cam_obj = -1, u_normal_cam_obj = -1, u_proj = -1, u_pixel_to_ray = -1, u_texture = -1,
        u_instance_id = -1, u_light_dir = -1, u_ambient = -1, u_flat_color = -1, u_light_rgb = -1;
  };
  struct ProgramKey {
    int color_mode = 0;  // 0 flat grey, 1 vertex colours, 2 texture; ignored unless rgb
    bool has_normals = false;
    bool rgb = false;
    bool normals = false;
    bool tinted = false;  // RenderOptions::light_rgb is not white; ignored unless rgb
    int Packed() const { return color_mode | (has_normals << 2) | (rgb << 3) | (normals << 4) | (tinted << 5); }
  };
  Rasterizer(const Functions& functions, const Config& config) : gl_(functions), config_(config) {}
  Status Init();
  Result<const Program*> GetProgram(ProgramKey key);
  Status ResizeTargets(int width, int height);
  Status ValidateRequest(const CameraIntrinsics& intrinsics, const Pose& T_world_cam,
                         const std::vector<RenderItem>& items, const RenderOptions& options) const;
  /// Clears the targets and draws the items (framebuffer bound, viewport set).
  Status DrawItems(const CameraIntrinsics& intrinsics, const Pose& T_world_cam, const std::vector<RenderItem>& items,
                   const RenderOptions& options);
  /// Sets the bound texture's filters for `options` when they differ from its current state.
  void SetSampling(GpuMesh* mesh, const RenderOptions& options);
  /// Draws the parts of `mesh` that may meet `frustum_model` (every triangle when culling is off).
  void DrawMesh(const GpuMesh& mesh, const ViewFrustum& frustum_model);
  /// Reads the targets `options` asks for into a new view.
  RenderedView ReadBack(const CameraIntrinsics& intrinsics, const Pose& T_world_cam, const RenderOptions& options);
  Status CheckGlError(const char* where) const;
  /// Compiles and links `defines` + each body. Errors carry the GL's log.
  Result<unsigned> LinkProgram(const std::string& defines, const char* vertex_body, const char* fragment_body);

  // gl_depth_views.cpp.
  struct InstancedProgram {
    unsigned id = 0, ubo = 0;
    int u_proj = -1, u_first = -1, u_tiles = -1;
  };
  Status ValidateDepthViews(const CameraIntrinsics& k, const std::vector<Pose>& T_world_cams, MeshHandle mesh,
                            const RenderOptions& options) const;
  /// Binds the depth-only program with the frame's uniforms and sets the depth target alone.
  Result<const Program*> BeginDepthViews(const Eigen::Matrix4f& projection);
  /// Clears the bound framebuffer's depth targets (eye z to 0, the depth buffer to far).
  void ClearDepthTargets();
  /// Draws what of `mesh` the view from T_world_cam may see (its frustum), with `program` bound.
  void DrawDepthView(const GpuMesh& mesh, const Program& program, const Pose& T_world_cam,
                     const ViewFrustum& frustum_cam);
  Status DrawTiles(const CameraIntrinsics& k, const std::vector<Pose>& T_world_cams, size_t first, size_t count,
                   int columns, const GpuMesh& mesh, const RenderOptions& options);
  Status DrawInstanced(const CameraIntrinsics& k, const std::vector<Pose>& T_world_cams, size_t first, size_t count,
                       int columns, int rows, const GpuMesh& mesh, const RenderOptions& options);
  Result<const InstancedProgram*> GetInstancedProgram();

  Functions gl_;
  Config config_;
  std::string gl_strings_;
  int max_width_ = 0, max_height_ = 0;
  bool reversed_z_ = false;
  float max_anisotropy_ = 1.0f;  // glClipControl available: [0, 1] depth with 1 at z_near, GL_GREATER
  std::map<int, Program> programs_;  // by ProgramKey::Packed()
  unsigned fbo_ = 0;
  unsigned color_rb_[4] = {0, 0, 0, 0};  // 0 RGBA8 rgb, 1 R32F eye z, 2 R16UI mask, 3 RGBA32F normals
  unsigned depth_rb_ = 0;                // DEPTH_COMPONENT32F, for the depth test only
  int target_width_ = 0, target_height_ = 0;
  std::vector<GpuMesh> meshes_;
  RenderStats last_stats_;
  std::vector<const void*> range_offsets_;  // scratch for glMultiDrawElements
  std::vector<GLsizei> range_counts_;
  InstancedProgram instanced_;                 // id 0 until first used
  std::vector<float> atlas_scratch_;           // the atlas read-back of RenderDepthViews
  std::vector<uint8_t> rgba_scratch_;  // RGBA8 read-back of the colour target (GL's memcpy path), then packed to RGB
};

}  // namespace perceptbench::gl
