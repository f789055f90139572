# pb_datasets: data model, procedural CAD library, mesh/cloud I/O, scenes, BOP I/O, cache, real-data loaders.
# Each sub-folder adds its own sources with target_sources() so modules can grow independently.
# pb_core: the dependency-free base every module links (Status, checks, atomic files, SHA-256, data
# root, camera intrinsics and Pose, images, rendered views, JSON field readers, the params codec).
add_library(pb_core STATIC
  core/atomic_file.cpp
  core/camera.cpp
  core/data_files.cpp
  core/data_root.cpp
  core/process_memory.cpp
  core/rendered_view.cpp
  core/sha256.cpp
)
target_link_libraries(pb_core PUBLIC pb_options PRIVATE OpenSSL::Crypto)

add_library(pb_datasets STATIC
  image_png.cpp
  mesh.cpp
  procedural/primitives.cpp
)
target_link_libraries(pb_datasets PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)  # image_png.cpp
# PCL only inside clouds/ and real/ (3 of ~25 sources; the headers forward-declare PCL types): PRIVATE,
# and no precompiled header.
target_link_libraries(pb_datasets PUBLIC pb_core PRIVATE pb_pcl)
foreach(sub procedural textures mesh_io mesh_folder clouds real bop cache raycast scenes trajectories worlds lod search_worlds sequences)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
