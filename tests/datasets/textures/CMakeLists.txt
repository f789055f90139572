# Product texture tests: label artwork and the UV-mapped atlases of boxes, cans and bottles.
target_sources(datasets_test PRIVATE
  label_artwork_test.cpp
  product_texture_test.cpp
  surface_textures_test.cpp
)
