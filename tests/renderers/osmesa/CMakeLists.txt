target_sources(renderers_test PRIVATE
  osmesa_renderer_test.cpp
)
