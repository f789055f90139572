target_sources(renderers_test PRIVATE
  camera_effects_test.cpp
  fast_normal_test.cpp
  kinect_model_equivalence_test.cpp
  kinect_model_fast_test.cpp
  kinect_model_simd_test.cpp
  kinect_model_test.cpp
  kinect_registration_test.cpp
  kinect_rgb_model_test.cpp
  laser_scan_test.cpp
  lidar_model_test.cpp
  sensor_params_json_test.cpp
)
target_link_libraries(renderers_test PRIVATE TBB::tbb)
target_link_libraries(renderers_test PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
