target_sources(renderers_test PRIVATE
  depth_views_test.cpp
  frustum_culling_test.cpp
  lod_render_test.cpp
  osmesa_renderer_test.cpp
  render_bytes_test.cpp
  texture_sampling_test.cpp
)

# Peer test against PCL's own renderer (pcl::apps::RenderViewsTesselatedSphere: libpcl_apps, VTK, X).
# Its own executable: it links VTK rendering and needs an X server, so ctest runs it under
# `xvfb-run -a` when available (it skips with a message when no display can be opened).
add_executable(pcl_renderer_peer_test pcl_renderer_peer_test.cpp)
target_link_libraries(pcl_renderer_peer_test PRIVATE pb_renderers pb_pcl GTest::gtest_main)
find_library(PB_PCL_APPS_LIBRARY pcl_apps)
find_package(X11)
find_path(PB_PCL_APPS_INCLUDE pcl/apps/render_views_tesselated_sphere.h PATHS ${PCL_INCLUDE_DIRS} NO_DEFAULT_PATH)
if(PB_PCL_APPS_LIBRARY AND PB_PCL_APPS_INCLUDE AND X11_FOUND AND TARGET VTK::CommonDataModel AND TARGET VTK::RenderingOpenGL2)
  target_compile_definitions(pcl_renderer_peer_test PRIVATE PB_HAVE_PCL_APPS=1)
  target_link_libraries(pcl_renderer_peer_test PRIVATE ${PB_PCL_APPS_LIBRARY} VTK::CommonCore VTK::CommonDataModel VTK::RenderingOpenGL2
                        X11::X11)
endif()
find_program(PB_XVFB_RUN xvfb-run)
if(PB_XVFB_RUN)
  add_test(NAME pcl_renderer_peer_test COMMAND ${PB_XVFB_RUN} -a $<TARGET_FILE:pcl_renderer_peer_test>)
else()
  add_test(NAME pcl_renderer_peer_test COMMAND pcl_renderer_peer_test)
endif()
set_tests_properties(pcl_renderer_peer_test PROPERTIES ENVIRONMENT "LP_NUM_THREADS=0" TIMEOUT 300)
