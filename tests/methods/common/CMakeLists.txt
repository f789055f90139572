# Shared algorithms of methods/common/.
target_sources(methods_test PRIVATE
  tabletop_segmentation_test.cpp
)
