# Paper p10 tests (Eqs. 3-11, Algorithms 1 and 2, the registered localizers).
target_sources(methods_test PRIVATE
  likelihood_test.cpp
  map_likelihoods_test.cpp
  map_size_test.cpp
  p10_localizer_test.cpp
  particle_filter_test.cpp
  plane_extraction_test.cpp
  plane_merging_test.cpp
)
