// OSMesa backend of the Renderer interface: an off-screen OpenGL core-profile context on Mesa's
// llvmpipe (no X server, no GPU). Meshes live in VBO/VAO/EBO buffers; each render draws into a
// framebuffer object with float targets and reads back:
//   depth   R32F eye-space z in metres written by the fragment shader (exact to the mesh up to float
//           precision; not from a 16/24-bit depth buffer), 0 = no return (background or outside
//           [z_near, z_far]);
//   rgb     RGBA8, albedo (vertex colours, texture, or grey 0.8) * Lambert shading
//           (ambient + (1 - ambient) * max(0, n . -l)) * light_rgb, two-sided; no gamma applied;
//           textures sampled as RenderOptions::texture_filter says (mipmaps built at Upload;
//           anisotropic filtering where the GL offers GL_EXT_texture_filter_anisotropic);
//   mask    R16UI instance id (RenderItem::instance_id; items with id 0 occlude but leave 0);
//   normals RGBA32F unit normals in the camera frame, facing the camera (0 where depth is 0).
// Camera: OpenCV frame (x right, y down, z forward, metres), pinhole CameraIntrinsics with pixel
// (u, v) centred at integer coordinates; image row 0 is the top row.
//
// Thread safety: a renderer is NOT thread-safe; use one renderer per thread (each owns its own GL
// context and meshes). Every public call makes the renderer's context current on the calling thread
// first (OSMesaMakeCurrent binds per thread), so several renderers in several threads, or several
// renderers interleaved on one thread, work. Do not call one renderer from two threads at once, and
// do not fork() after creating one (llvmpipe's worker threads are not copied; spawn instead).
// Set LP_NUM_THREADS=0 before the first context to rasterize on the calling thread only (one core,
// and it avoids a known llvmpipe exit hang; shared/reference/reliability.md 1.4).
//
// Mesa removed OSMesa in 25.1: the GL work lives in gl_rasterizer.h, so an EGL-surfaceless backend
// only needs a context and a proc loader.
#pragma once

#include <memory>

#include "datasets/core/status.h"
#include "renderers/renderer.h"

namespace perceptbench {

struct OsmesaOptions {
  int gl_major = 4;  // requested core-profile version (Debian 12 llvmpipe offers 4.5)
  int gl_minor = 5;
  /// When the requested version is refused, retry with 3.3 core (the shaders' minimum).
  bool fallback_to_gl33 = true;
  /// Skip triangles facing away from the camera (Mesh winding: counter-clockwise seen from outside).
  /// Lossless, and ~1.5-2x faster on llvmpipe, only for closed, consistently wound meshes seen from
  /// outside and not cut by z_near; open meshes, planes seen from behind, or a camera inside a mesh
  /// lose surfaces. Off by default (two-sided rendering).
  bool cull_back_faces = false;
  /// Draw only the parts of each mesh whose bounding box meets the view frustum (mesh_chunks.h:
  /// runs of consecutive triangles, boxes computed at Upload). Lossless: the chunks keep the mesh's
  /// triangle order and the test is conservative, so the images are bit-identical to drawing all
  /// (tests/renderers/osmesa/frustum_culling_test.cpp); off only to measure what it saves.
  bool frustum_culling = true;
  /// Checks the version is >= 3.3; names the bad field.
  Status Validate() const;
};

/// Creates an OSMesa context, checks OSMesaMakeCurrent, loads GL through OSMesaGetProcAddress and
/// compiles the shaders. Unavailable when OSMesa or the GL version cannot be had.
Result<std::unique_ptr<Renderer>> CreateOsmesaRenderer(const OsmesaOptions& options = {});

}  // namespace perceptbench
