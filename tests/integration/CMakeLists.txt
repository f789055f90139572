# Integration tests: bash scripts driving the real perceptbench CLI (and, for the Slurm test, a real
# single-node Slurm). Exit code 77 means skipped (missing packages, not root, daemons do not start).
# They need the perceptbench target built; run them with `ctest -L integration`.
if(NOT TARGET perceptbench)
  return()
endif()
find_program(PB_BASH bash REQUIRED)

function(pb_integration_test name script timeout_s)
  add_test(NAME integration.${name}
           COMMAND ${PB_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/${script} $<TARGET_FILE:perceptbench> ${PROJECT_SOURCE_DIR})
  set_tests_properties(integration.${name} PROPERTIES
    SKIP_RETURN_CODE 77
    TIMEOUT ${timeout_s}
    LABELS integration
    ENVIRONMENT "LP_NUM_THREADS=0"
    ${ARGN})
endfunction()

# Runs shards concurrently on both cores; its own Slurm uses fresh random ports.
pb_integration_test(slurm_array slurm_array_test.sh 300 PROCESSORS 2)
# Shards run three at once (GNU parallel) when it is installed.
pb_integration_test(shard_merge_cli shard_merge_cli_test.sh 300 PROCESSORS 2)
pb_integration_test(cli_exit_codes cli_exit_codes_test.sh 300)
# Signals a real run 3 s into a long training (about 10 s).
pb_integration_test(stop_during_training stop_during_training_test.sh 120)
# 20 SIGKILLs at seeded atomic-write points of a quick run, each resumed (about 20 s).
pb_integration_test(kill_resume kill_resume_test.sh 300)
# scripts/nightly.sh at quick size on two experiments, three nights: no baseline, baseline, planted
# regression in p14's GNG (about 10 s).
pb_integration_test(nightly_regression nightly_regression_test.sh 300 PROCESSORS 2)
# About 50 adversarial inputs through the CLI, each refused with exit 2 and one line (a few seconds).
pb_integration_test(adversarial_inputs adversarial_inputs_test.sh 300)
# Four quick runs of the sanity VFH experiment with the render cache, stats and prunes (about 20 s).
pb_integration_test(cache_cli cache_cli_test.sh 300)
# Eight bad p09_milp_search files, each refused with exit 2 naming the key (a few seconds).
pb_integration_test(p09_bad_input p09_bad_input_test.sh 120)
# Four quick runs of p14 ground truth / p01 occlusion sweep, whose PCL calls print (about 10 s).
pb_integration_test(library_console library_console_test.sh 300)
# Quick runs of p01 Table I (claims, gallery), p01 mOSD (no claims) and p15 Table II, each report and
# their index opened in headless Chromium (about 30 s).
pb_integration_test(real_report_browser real_report_browser_test.sh 300 PROCESSORS 2)
# `perceptbench sequence`: a 12-frame 80 x 60 tour as a TUM folder, and six bad inputs (a few seconds).
pb_integration_test(sequence_cli sequence_cli_test.sh 300)

# Every experiment file, run through the real CLI in its `quick:` configuration (the same code paths
# as the full run, small sizes): a file that no longer parses, a failing row or a report that cannot
# be written fails here. Full sizes run in scripts/run.sh --full and nightly.
file(GLOB pb_experiment_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/experiments/*/*.yaml)
list(SORT pb_experiment_files)
foreach(spec ${pb_experiment_files})
  get_filename_component(stem ${spec} NAME_WE)
  get_filename_component(dir ${spec} DIRECTORY)
  get_filename_component(group ${dir} NAME)
  set(out ${CMAKE_BINARY_DIR}/experiment_quick/${group}_${stem})
  add_test(NAME experiment_quick.${group}.${stem}
           COMMAND ${PB_BASH} -c "rm -rf \"$1\" && exec \"$0\" run \"$2\" --quick --threads 2 --out \"$1\""
                   $<TARGET_FILE:perceptbench> ${out} ${spec})
  set_tests_properties(experiment_quick.${group}.${stem} PROPERTIES
    TIMEOUT 900 PROCESSORS 2 LABELS "experiment;integration" ENVIRONMENT "LP_NUM_THREADS=0")
endforeach()
