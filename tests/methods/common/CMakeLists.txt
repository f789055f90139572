# Shared algorithms of methods/common/.
target_sources(methods_test PRIVATE
  icp_test.cpp
  tabletop_segmentation_test.cpp
)
