# OpenCV baselines of the image task families (issue 15): SIFT / ORB / AKAZE local features,
# brute-force ratio-test retrieval, template-matching and LINE-2D / LINEMOD (cv::linemod) detection.
target_sources(pb_methods PRIVATE
  bf_ratio_retriever.cpp
  box_suppression.cpp
  feature_retriever.cpp
  feature_matching.cpp
  image_input.cpp
  libsiftfast.cpp
  linemod_detector.cpp
  opencv_features.cpp
  template_matching.cpp
  vocabulary_tree_retriever.cpp
)
target_link_libraries(pb_methods PRIVATE opencv_core opencv_imgproc opencv_features2d opencv_rgbd)
# libsiftfast (paper p07's SIFT): Debian 12's libotbsiftfast-8.1-1 ships the library without a header or a
# development symlink (libsiftfast_c_api.h declares its C API), so it is found by its file name.
find_library(PB_LIBSIFTFAST_LIBRARY NAMES otbsiftfast-8.1 libotbsiftfast-8.1.so.1)
if(PB_LIBSIFTFAST_LIBRARY)
  target_link_libraries(pb_methods PRIVATE ${PB_LIBSIFTFAST_LIBRARY})
  target_compile_definitions(pb_methods PRIVATE PB_HAVE_LIBSIFTFAST=1)
else()
  message(STATUS "libsiftfast not found (Debian package libotbsiftfast-8.1-1): the libsiftfast detector is unavailable")
endif()
