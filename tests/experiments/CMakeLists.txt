# experiments_test: spec parsing and runner mechanics (plus evaluators_test from its own folder).
add_subdirectory(evaluators)

add_executable(experiments_test
  spec/config_node_test.cpp
  spec/experiment_spec_test.cpp
  protocols/protocol_test.cpp
  protocols/stratified_folds_test.cpp
  runner/run_manifest_test.cpp
  runner/runner_test.cpp
  runner/command_list_test.cpp
  runner/catalog_test.cpp
  runner/commands_test.cpp
  runner/progress_test.cpp
  runner/render_command_test.cpp
  runner/thread_budget_test.cpp
  runner/report_output_test.cpp
  runner/data_provenance_test.cpp
  families/classification_test.cpp
  families/classification_mesh_folder_test.cpp
  families/family_conformance_test.cpp
  families/kit/claims_test.cpp
  families/kit/classified_fields_test.cpp
  families/kit/classification_summary_test.cpp
  families/kit/head_to_head_test.cpp
  families/kit/metric_sink_test.cpp
  families/kit/overlay_picture_test.cpp
  families/kit/row_schema_test.cpp
  families/kit/trained_classifiers_test.cpp
  families/method_specs_test.cpp
  families/render_check_test.cpp
  families/spec_readers_test.cpp
  runner/library_output_test.cpp
)
target_link_libraries(experiments_test PRIVATE pb_experiments TBB::tbb GTest::gtest_main)
pb_pcl_precompiled_headers(experiments_test)

# One sub-folder per paper's families (tests/experiments/families/<pNN_name>/CMakeLists.txt adds its
# tests with target_sources(experiments_test PRIVATE ...)); picked up automatically, sorted.
file(GLOB pb_family_test_subdirs LIST_DIRECTORIES false CONFIGURE_DEPENDS
  RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/families/*/CMakeLists.txt)
list(SORT pb_family_test_subdirs)
foreach(sub_file ${pb_family_test_subdirs})
  get_filename_component(sub ${sub_file} DIRECTORY)
  add_subdirectory(${sub})
endforeach()
gtest_discover_tests(experiments_test DISCOVERY_TIMEOUT 120)
