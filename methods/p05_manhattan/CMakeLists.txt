# Paper p05: Olufs and Vincze 2011, Manhattan-frame MSAC from normals and label-constrained ICP mapping.
target_sources(pb_methods PRIVATE
  constrained_icp.cpp
  label_map.cpp
  manhattan_mapper.cpp
  manhattan_msac.cpp
  msac_estimator.cpp
  normal_baselines.cpp
  normals.cpp
  register_p05.cpp
)
# The scorer's inner loop vectorises only when sqrt need not set errno (its argument is >= 0) and
# its float sum may be reassociated (no NaN / infinity / signed-zero cases arise in it).
set_source_files_properties(manhattan_msac.cpp TARGET_DIRECTORY pb_methods PROPERTIES
  COMPILE_OPTIONS "-fno-math-errno;-fassociative-math;-fno-signed-zeros;-fno-trapping-math")
find_package(OpenCV 4 REQUIRED COMPONENTS photo rgbd)  # cv::inpaint (hole_fill: inpaint), FALS normals
target_link_libraries(pb_methods PRIVATE opencv_photo)
target_link_libraries(pb_methods PRIVATE octomap)  # per-label maps (label_map.cpp)
target_link_libraries(pb_methods PRIVATE opencv_rgbd)  # FALS normals (normal_baselines.cpp)
