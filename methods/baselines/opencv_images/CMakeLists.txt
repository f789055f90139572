# OpenCV baselines of the image task families (issue 15): SIFT / ORB / AKAZE local features,
# brute-force ratio-test retrieval, template-matching and LINE-2D / LINEMOD (cv::linemod) detection.
target_sources(pb_methods PRIVATE
  bf_ratio_retriever.cpp
  box_suppression.cpp
  feature_retriever.cpp
  feature_matching.cpp
  image_input.cpp
  linemod_detector.cpp
  opencv_features.cpp
  template_matching.cpp
  vocabulary_tree_retriever.cpp
)
target_link_libraries(pb_methods PRIVATE opencv_core opencv_imgproc opencv_features2d opencv_rgbd)
