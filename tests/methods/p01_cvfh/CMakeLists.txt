if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/affordances/CMakeLists.txt)
  add_subdirectory(affordances)
endif()
