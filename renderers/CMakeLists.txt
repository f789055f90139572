# pb_renderers: renderer interface, OSMesa backend, view sampling, sensor models.
add_library(pb_renderers STATIC
  camera.cpp
)
target_link_libraries(pb_renderers PUBLIC pb_datasets)
