# Sensor models applied after rendering: Kinect v1 structured light, rotating multi-beam LIDAR,
# planar laser scanner; camera effects on RGB (blur, exposure, noise, gamma, JPEG).
target_sources(pb_renderers PRIVATE
  camera_effects.cpp
  fast_normal.cpp
  kinect_model.cpp
  kinect_model_fast.cpp
  kinect_model_simd.cpp
  kinect_rgb_model.cpp
  laser_scan.cpp
  lidar_model.cpp
  sensor_params_json.cpp
)
# The fast and lanes engines' loops vectorise only when sqrt need not set errno (its arguments are >= 0);
# the lanes engine's branch-free loops also need -fno-trapping-math (no floating-point traps are enabled,
# so GCC may evaluate both sides of a select): neither flag changes a result, nor needs a -march. The lanes
# engine's passes are also compiled for AVX2 and AVX-512 (target wrappers, picked by the CPU at run time);
# -ffp-contract=off keeps every product and sum rounded on its own, so the AVX and the SSE2 code give the
# same bits (no fused multiply-add; no approximate reciprocals without -ffast-math; kinect_model_simd_test).
set_source_files_properties(kinect_model_fast.cpp TARGET_DIRECTORY pb_renderers PROPERTIES
  COMPILE_OPTIONS "-fno-math-errno")
set_source_files_properties(kinect_model_simd.cpp TARGET_DIRECTORY pb_renderers PROPERTIES
  COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math;-ffp-contract=off")
target_link_libraries(pb_renderers PRIVATE TBB::tbb nlohmann_json::nlohmann_json)
target_link_libraries(pb_renderers PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
