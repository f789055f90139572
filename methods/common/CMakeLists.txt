# Algorithms several papers' families share (table-top segmentation, ICP, the vocabulary tree, ...):
# methods, not experiment code, so they depend only on datasets' types, PCL and OpenCV's core.
target_sources(pb_methods PRIVATE
  icp.cpp
  lccp_segmentation.cpp
  organized_segmentation.cpp
  planar_particles.cpp
  tabletop_segmentation.cpp
  vocabulary_kmeans.cpp
  vocabulary_tree.cpp
  vocabulary_tree_io.cpp
)
target_link_libraries(pb_methods PRIVATE opencv_core)  # vocabulary tree: cv::Mat, SIMD distance kernels
