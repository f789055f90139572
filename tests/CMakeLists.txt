# Tests mirror the source tree: one executable per module keeps link time low on 2 cores.
# Sub-folders add their sources to the module's executable with target_sources().
foreach(module datasets renderers methods experiments reports)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
foreach(extra integration peer fuzz bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${extra}/CMakeLists.txt)
    add_subdirectory(${extra})
  endif()
endforeach()
