target_sources(renderers_test PRIVATE
  kinect_model_test.cpp
)
