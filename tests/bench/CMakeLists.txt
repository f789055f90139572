# Google Benchmark targets (speed is measured here, never asserted in unit tests).
if(PB_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)

  # render_bench: OSMesa renderer vs PCL's RenderViewsTesselatedSphere (libpcl_apps + VTK + X; run
  # under `xvfb-run -a`, the PCL part is skipped with a message when no display can be opened).
  add_executable(render_bench render_bench.cpp)
  target_link_libraries(render_bench PRIVATE pb_renderers pb_pcl benchmark::benchmark Threads::Threads)
  find_library(PB_PCL_APPS_LIBRARY pcl_apps)
  find_package(X11)
  find_path(PB_PCL_APPS_INCLUDE pcl/apps/render_views_tesselated_sphere.h PATHS ${PCL_INCLUDE_DIRS} NO_DEFAULT_PATH)
  if(PB_PCL_APPS_LIBRARY AND PB_PCL_APPS_INCLUDE AND X11_FOUND AND TARGET VTK::CommonDataModel AND TARGET VTK::RenderingOpenGL2)
    target_compile_definitions(render_bench PRIVATE PB_HAVE_PCL_APPS=1)
    target_link_libraries(render_bench PRIVATE ${PB_PCL_APPS_LIBRARY} VTK::CommonCore VTK::CommonDataModel VTK::RenderingOpenGL2 X11::X11)
  else()
    message(STATUS "render_bench: PCL apps (RenderViewsTesselatedSphere) or X11 not found; PCL comparison disabled")
  endif()

  # One sub-folder per paper (tests/bench/<pNN_name>/CMakeLists.txt adds its benchmark executables).
  file(GLOB pb_bench_subdirs LIST_DIRECTORIES false CONFIGURE_DEPENDS
    RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
  list(SORT pb_bench_subdirs)
  foreach(sub_file ${pb_bench_subdirs})
    get_filename_component(sub ${sub_file} DIRECTORY)
    add_subdirectory(${sub})
  endforeach()
endif()
