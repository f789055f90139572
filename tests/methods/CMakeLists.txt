# methods_test: unit tests of methods/api, the baselines, and the conformance suites that run over
# every registered method of each family. Other folders here (one per paper) that have a
# CMakeLists.txt add their tests with target_sources(methods_test PRIVATE ...); they are picked up
# automatically (sorted).
add_executable(methods_test
  api/extraction_cache_test.cpp
  api/label_ranking_test.cpp
  api/method_registry_test.cpp
  api/stage_times_test.cpp
  api/serial_kdtree_test.cpp
  api/nearest_point_tree_test.cpp
  api/sequence_runs_test.cpp
  baselines/vfh_nn/vfh_nn_test.cpp
  baselines/fixed_order_search/fixed_order_search_test.cpp
  baselines/gicp_odometry/gicp_odometry_test.cpp
  baselines/opencv_rgbd_odometry/opencv_rgbd_odometry_test.cpp
  baselines/mcl/mcl_localizer_test.cpp
  baselines/thumbnail_nn/thumbnail_nn_test.cpp
  baselines/opencv_images/box_suppression_test.cpp
  baselines/opencv_images/libsiftfast_test.cpp
  baselines/opencv_images/linemod_detector_test.cpp
  baselines/opencv_images/opencv_images_test.cpp
  conformance/active_searcher_conformance_test.cpp
  conformance/classifier_conformance_test.cpp
  conformance/conformance_data.cpp
  conformance/image_conformance_data.cpp
  conformance/image_retriever_conformance_test.cpp
  conformance/local_feature_conformance_test.cpp
  conformance/localizer_conformance_test.cpp
  conformance/manhattan_conformance_data.cpp
  conformance/manhattan_estimator_conformance_test.cpp
  conformance/object_detector_2d_conformance_test.cpp
  conformance/odometry_conformance_test.cpp
  conformance/place_recognizer_conformance_test.cpp
  conformance/pose_estimator_conformance_test.cpp
  conformance/search_planner_conformance_test.cpp
  conformance/sequence_conformance_data.cpp
  conformance/surface_reconstructor_conformance_test.cpp
  baselines/greedy_projection/greedy_projection_test.cpp
  baselines/marching_cubes/marching_cubes_test.cpp
  baselines/poisson/poisson_test.cpp
  baselines/vfh_nn/vfh_nn_pose_test.cpp
  register_builtin_test.cpp
)
# pb_evaluators: the conformance suites score poses / surfaces with the harness's own metrics.
target_link_libraries(methods_test PRIVATE pb_methods pb_evaluators GTest::gtest_main)
pb_pcl_precompiled_headers(methods_test)
# register_builtin_test reads the method table of methods/README.md.
set_source_files_properties(register_builtin_test.cpp PROPERTIES
  COMPILE_DEFINITIONS PB_METHODS_README="${PROJECT_SOURCE_DIR}/methods/README.md")

file(GLOB pb_methods_test_subdirs LIST_DIRECTORIES false CONFIGURE_DEPENDS
  RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
list(SORT pb_methods_test_subdirs)
foreach(sub_file ${pb_methods_test_subdirs})
  get_filename_component(sub ${sub_file} DIRECTORY)
  add_subdirectory(${sub})
endforeach()
gtest_discover_tests(methods_test DISCOVERY_TIMEOUT 120)
