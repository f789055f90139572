# Paper p03 method tests (alignment variants, residuals, Global PCA, the four classifiers).
target_sources(methods_test PRIVATE
  alignment_test.cpp
  classifiers_test.cpp
)
