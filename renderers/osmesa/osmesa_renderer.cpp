#include "renderers/osmesa/osmesa_renderer.h"

#include <GL/osmesa.h>

#include <string>
#include <vector>

#include "renderers/depth_views.h"
#include "renderers/osmesa/gl_rasterizer.h"

namespace perceptbench {
namespace {

void* OsmesaProcLoader(const char* name) { return reinterpret_cast<void*>(OSMesaGetProcAddress(name)); }

OSMesaContext CreateContext(int major, int minor) {
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         0,  // the default framebuffer is a 1x1 dummy; rendering goes to an FBO
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_ACCUM_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         major,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         minor,
                         0};
  return OSMesaCreateContextAttribs(attribs, nullptr);
}

// Both interfaces on one context: Upload serves either.
class OsmesaRenderer final : public Renderer, public DepthViewRenderer {
 public:
  OsmesaRenderer(OSMesaContext context, std::unique_ptr<uint8_t[]> dummy, const OsmesaOptions& options)
      : context_(context), dummy_(std::move(dummy)), options_(options) {}

  ~OsmesaRenderer() override {
    if (MakeCurrent().ok()) rasterizer_.reset();  // GL objects need their context current
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(context_);
  }

  Status Init() {
    PB_RETURN_IF_ERROR(MakeCurrent());
    PB_ASSIGN_OR_RETURN(const gl::Functions functions, gl::LoadFunctions(&OsmesaProcLoader));
    gl::Rasterizer::Config config;
    config.cull_back_faces = options_.cull_back_faces;
    config.frustum_culling = options_.frustum_culling;
    PB_ASSIGN_OR_RETURN(rasterizer_, gl::Rasterizer::Create(functions, config));
    description_ = "osmesa (" + rasterizer_->gl_strings() + "; max " + std::to_string(rasterizer_->max_width()) +
                   "x" + std::to_string(rasterizer_->max_height()) +
                   (options_.cull_back_faces ? "; back faces culled" : "") +
                   (options_.frustum_culling ? "" : "; no frustum culling") + ")";
    return Status::Ok();
  }

  std::string Description() const override { return description_; }
  float MaxTextureAnisotropy() const override { return rasterizer_->max_anisotropy(); }

  Result<MeshHandle> Upload(const Mesh& mesh) override {
    PB_RETURN_IF_ERROR(MakeCurrent());
    return rasterizer_->Upload(mesh);
  }

  Result<RenderedView> Render(const CameraIntrinsics& intrinsics, const Pose& T_world_cam,
                              const std::vector<RenderItem>& items, const RenderOptions& options) override {
    PB_RETURN_IF_ERROR(MakeCurrent());
    return rasterizer_->Render(intrinsics, T_world_cam, items, options);
  }

  Status RenderDepthViews(const CameraIntrinsics& intrinsics, const std::vector<Pose>& T_world_cams, MeshHandle mesh,
                          DepthViewsMethod method, std::vector<float>* depth, const RenderOptions& options) override {
    PB_RETURN_IF_ERROR(MakeCurrent());
    return rasterizer_->RenderDepthViews(intrinsics, T_world_cams, mesh, method, options, depth);
  }

  RenderStats LastRenderStats() const override { return rasterizer_->last_stats(); }

 private:
  // OSMesaMakeCurrent binds per thread; called at the start of every call so renderers can be used
  // from several threads (one each) and interleaved with other GL contexts on one thread.
  Status MakeCurrent() const {
    if (!OSMesaMakeCurrent(context_, dummy_.get(), GL_UNSIGNED_BYTE, 1, 1)) {
      return Unavailable("OSMesaMakeCurrent failed");
    }
    return Status::Ok();
  }

  OSMesaContext context_;
  std::unique_ptr<uint8_t[]> dummy_;  // 1x1 RGBA default framebuffer
  OsmesaOptions options_;
  std::unique_ptr<gl::Rasterizer> rasterizer_;
  std::string description_;
};

}  // namespace

Status OsmesaOptions::Validate() const {
  if (gl_major < 3 || (gl_major == 3 && gl_minor < 3) || gl_minor < 0) {
    return InvalidInput("OsmesaOptions.gl_major/gl_minor: " + std::to_string(gl_major) + "." +
                        std::to_string(gl_minor) + " is below the required 3.3");
  }
  return Status::Ok();
}

Result<std::unique_ptr<Renderer>> CreateOffscreenRenderer() { return CreateOsmesaRenderer(); }

namespace {

Result<std::unique_ptr<OsmesaRenderer>> MakeOsmesaRenderer(const OsmesaOptions& options) {
  PB_RETURN_IF_ERROR(options.Validate());
  OSMesaContext context = CreateContext(options.gl_major, options.gl_minor);
  if (context == nullptr && options.fallback_to_gl33) context = CreateContext(3, 3);
  if (context == nullptr) {
    return Unavailable("OSMesaCreateContextAttribs failed for a " + std::to_string(options.gl_major) + "." +
                       std::to_string(options.gl_minor) + " core profile" +
                       (options.fallback_to_gl33 ? " and for 3.3" : ""));
  }
  auto dummy = std::make_unique<uint8_t[]>(4);
  auto renderer = std::make_unique<OsmesaRenderer>(context, std::move(dummy), options);
  PB_RETURN_IF_ERROR(renderer->Init());
  return renderer;
}

}  // namespace

Result<std::unique_ptr<Renderer>> CreateOsmesaRenderer(const OsmesaOptions& options) {
  PB_ASSIGN_OR_RETURN(std::unique_ptr<OsmesaRenderer> renderer, MakeOsmesaRenderer(options));
  return std::unique_ptr<Renderer>(std::move(renderer));
}

Result<std::unique_ptr<DepthViewRenderer>> CreateOffscreenDepthViewRenderer() {
  PB_ASSIGN_OR_RETURN(std::unique_ptr<OsmesaRenderer> renderer, MakeOsmesaRenderer(OsmesaOptions()));
  return std::unique_ptr<DepthViewRenderer>(std::move(renderer));
}

}  // namespace perceptbench
