# pb_experiments: experiment files (spec), planning/running/sharding/merging (runner), task families
# and the perceptbench CLI. Evaluators (pure metric functions) are their own small library.
add_subdirectory(evaluators)

add_library(pb_experiments STATIC
  spec/config_node.cpp
  spec/experiment_spec.cpp
  protocols/protocol.cpp
  protocols/protocol_plan.cpp
  protocols/stratified_folds.cpp
  runner/artifact_store.cpp
  runner/cache_command.cpp
  runner/catalog.cpp
  runner/commands.cpp
  runner/data_provenance.cpp
  runner/library_output.cpp
  runner/render_command.cpp
  runner/progress.cpp
  runner/provenance.cpp
  runner/report_output.cpp
  runner/run_manifest.cpp
  runner/runner.cpp
  runner/sequence_command.cpp
  runner/task_family.cpp
  runner/thread_budget.cpp
  runner/trial_store.cpp
  runner/worker_context.cpp
  families/classification.cpp
  families/kit/claims.cpp
  families/kit/classified_fields.cpp
  families/kit/classification_summary.cpp
  families/kit/group_summaries.cpp
  families/kit/head_to_head.cpp
  families/kit/mesh_folder_dataset.cpp
  families/kit/overlay_picture.cpp
  families/kit/metric_sink.cpp
  families/kit/row_index.cpp
  families/kit/row_schema.cpp
  families/kit/stage_times_per_frame.cpp
  families/kit/trained_classifiers.cpp
  families/kit/trace_summaries.cpp
  families/kit/trial_rows.cpp
  families/method_specs.cpp
  families/register_builtin_families.cpp
  families/render_check.cpp
  families/spec_readers.cpp
)
target_link_libraries(pb_experiments PUBLIC pb_options pb_datasets pb_renderers pb_methods pb_reports pb_evaluators
  yaml-cpp nlohmann_json::nlohmann_json ${OpenCV_LIBS} Threads::Threads)
target_link_libraries(pb_experiments PRIVATE TBB::tbb)  # runner/thread_budget.cpp: tbb::global_control
target_link_libraries(pb_experiments PRIVATE pb_sequences pb_rendered_sequences)  # runner/sequence_command.cpp, families/sequence_odometry
pb_pcl_precompiled_headers(pb_experiments)

# One sub-folder per paper's families (experiments/families/<pNN_name>/CMakeLists.txt adds its sources
# with target_sources(pb_experiments PRIVATE ...)); picked up automatically, sorted.
file(GLOB pb_family_subdirs LIST_DIRECTORIES false CONFIGURE_DEPENDS
  RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/families/*/CMakeLists.txt)
list(SORT pb_family_subdirs)
foreach(sub_file ${pb_family_subdirs})
  get_filename_component(sub ${sub_file} DIRECTORY)
  add_subdirectory(${sub})
endforeach()

add_executable(perceptbench runner/main.cpp)
target_link_libraries(perceptbench PRIVATE pb_experiments CLI11::CLI11)
# The CLI finds experiment files relative to the source tree when given a bare name.
target_compile_definitions(perceptbench PRIVATE PB_EXPERIMENTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
