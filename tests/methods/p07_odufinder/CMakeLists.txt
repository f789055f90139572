# Paper p07 ODUfinder tests (the radius law and region growing, fusion, unknown flag, learning).
target_sources(methods_test PRIVATE
  odufinder_test.cpp
  over_segmentation_test.cpp
)
