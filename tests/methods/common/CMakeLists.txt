# Shared algorithms of methods/common/.
target_sources(methods_test PRIVATE
  icp_test.cpp
  lccp_segmentation_test.cpp
  organized_segmentation_test.cpp
  tabletop_segmentation_test.cpp
  vocabulary_tree_test.cpp
)
# vocabulary_tree_test: SIFT and ORB descriptors of seeded artwork, brute-force matching.
target_link_libraries(methods_test PRIVATE opencv_features2d opencv_imgproc opencv_core)
