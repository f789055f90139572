add_executable(renderers_test)  # sources from the sub-folders
target_link_libraries(renderers_test PRIVATE pb_renderers pb_worlds pb_lod pb_pcl GTest::gtest_main)
foreach(sub osmesa views sensors sequences)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
gtest_discover_tests(renderers_test DISCOVERY_TIMEOUT 120)
