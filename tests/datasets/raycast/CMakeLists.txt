target_sources(datasets_test PRIVATE
  ray_caster_test.cpp
)
