# Paper p01 (Aldoma, Vincze, Rusu 2011). Placeholder committed by the p01 experiment helper so the
# affordances/ sub-folder builds; the p01 method helper replaces this file with the CVFH/CRH sources.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/affordances/CMakeLists.txt)
  add_subdirectory(affordances)
endif()
