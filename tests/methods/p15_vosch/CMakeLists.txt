# p15 (Kanezaki et al. 2011) tests; OpenCV's imgproc for the THRESH_OTSU comparison.
target_sources(methods_test PRIVATE vosch_descriptor_test.cpp vosch_classifier_test.cpp lsm_moments_test.cpp fig4_mechanism_test.cpp)
target_link_libraries(methods_test PRIVATE opencv_imgproc opencv_core)
