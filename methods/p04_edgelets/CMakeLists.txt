# Paper p04: edgelet constellations over fixed paths (LSD / contrib FLD edgelets, indexed library, ICE).
find_package(OpenCV 4 REQUIRED COMPONENTS ximgproc)
target_sources(pb_methods PRIVATE
  constellation.cpp
  edgelets.cpp
  depth_regions.cpp
  ice.cpp
  library.cpp
  p04_edgelets.cpp
  recall_stages.cpp
  search.cpp
)
target_link_libraries(pb_methods PRIVATE opencv_core opencv_imgproc opencv_ximgproc)
