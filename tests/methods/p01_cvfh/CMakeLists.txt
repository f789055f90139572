target_sources(methods_test PRIVATE
  histogram_metric_test.cpp
  cvfh_test.cpp
  crh_test.cpp
  p01_recognizer_test.cpp
  our_cvfh_test.cpp
  p01_training_views_test.cpp
)
add_subdirectory(affordances)
