# Paper p01 (Aldoma, Vincze, Rusu 2011): CVFH + CRH recognition with 6-DOF pose (this folder) and
# stable poses / 0-order affordances (affordances/, when present).
target_sources(pb_methods PRIVATE
  cvfh.cpp
  crh.cpp
  pcl_descriptors.cpp
  esf_descriptor.cpp
  p01_recognizer.cpp
  roll_refinement.cpp
  view_symmetry.cpp
  p01_classifier.cpp
)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/affordances/CMakeLists.txt)
  add_subdirectory(affordances)
endif()
