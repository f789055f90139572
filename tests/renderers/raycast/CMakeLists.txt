target_sources(renderers_test PRIVATE
  ray_caster_test.cpp
)
