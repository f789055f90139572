target_sources(renderers_test PRIVATE
  image_truth_test.cpp
  view_sampling_test.cpp
  organized_cloud_test.cpp
)
