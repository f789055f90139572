# OSMesa backend: an off-screen GL 4.5 (>= 3.3) core context on Mesa's llvmpipe.
# GL entry points are loaded through OSMesaGetProcAddress (gl_functions.h), so nothing links libGL.
target_sources(pb_renderers PRIVATE
  gl_depth_views.cpp
  gl_functions.cpp
  gl_rasterizer.cpp
  gl_read_back.cpp
  mesh_chunks.cpp
  osmesa_renderer.cpp
)
target_link_libraries(pb_renderers PUBLIC PkgConfig::OSMESA)
