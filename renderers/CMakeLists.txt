# pb_renderers: renderer interface, OSMesa backend, view sampling, CPU ray casting, sensor models.
add_library(pb_renderers STATIC
  camera.cpp
)
# PCL only in views/organized_cloud.cpp (its header forward-declares the cloud types).
target_link_libraries(pb_renderers PUBLIC pb_datasets PRIVATE pb_pcl)
foreach(sub osmesa views raycast sensors)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
