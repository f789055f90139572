target_sources(renderers_test PRIVATE
  view_sampling_test.cpp
  organized_cloud_test.cpp
)
