# Procedural product textures: seeded label artwork (OpenCV drawing) and UV-mapped texture atlases
# for the CAD library's boxes, cans and bottles.
target_sources(pb_datasets PRIVATE
  label_artwork.cpp
  product_texture.cpp
  surface_textures.cpp
)
target_link_libraries(pb_datasets PRIVATE opencv_core opencv_imgproc)
