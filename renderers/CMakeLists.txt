# pb_renderers: renderer interface, OSMesa backend, view sampling, sensor models. Sources come from
# the sub-folders (target_sources); the CPU ray caster is in datasets/raycast.
add_library(pb_renderers STATIC)
# PCL only in views/organized_cloud.cpp (its header forward-declares the cloud types).
target_link_libraries(pb_renderers PUBLIC pb_datasets PRIVATE pb_pcl)
foreach(sub osmesa views sensors sequences)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
