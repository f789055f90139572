# Paper p04 edgelet-constellation tests (geometry, enumeration, ICE, search, the registered detector).
target_sources(methods_test PRIVATE
  constellation_test.cpp
  depth_regions_test.cpp
  p04_edgelets_test.cpp
)
target_link_libraries(methods_test PRIVATE opencv_core opencv_imgproc)
