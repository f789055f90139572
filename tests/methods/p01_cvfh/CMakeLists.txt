target_sources(methods_test PRIVATE
  histogram_metric_test.cpp
  cvfh_test.cpp
  crh_test.cpp
  p01_recognizer_test.cpp
  our_cvfh_test.cpp
  p01_training_views_test.cpp
  roll_refinement_test.cpp
  p01_validation_views.cpp
  p01_settings_validation_test.cpp
)
add_subdirectory(affordances)
