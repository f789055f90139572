# libFuzzer targets (reliability.md G1 + fuzzing). The main build uses g++, and libFuzzer needs clang, so each
# fuzzer is compiled here by custom commands that call clang++ with -fsanitize=fuzzer,address on the sources it
# needs (not on the g++-built static libraries). System libraries (assimp, OpenCV, OpenSSL, PCL) are linked as
# they are, uninstrumented: coverage feedback and ASan checks cover our code, while crashes, hangs and OOMs
# anywhere (assimp included) are still caught.
#
#   pb_add_fuzzer(<name> <source>... [ARCHIVES <static-library-target>...] [LINK <target-or-library>...]
#                 [CMAKE_LINK <target>...] [INCLUDE_DIRS <dir>...] [DEFINES <macro>...] [MAX_LEN <bytes>]
#                 [SMOKE_SECONDS <s>])
#
# ARCHIVES are our g++-built static libraries, linked uninstrumented after the clang objects: for code
# the fuzzer only calls to make its seeds (e.g. the procedural CAD library), not code under test.
# CMAKE_LINK: the fuzzer is a CMake executable of the clang objects linked against these targets with
# their whole transitive link line (PCL, VTK, OpenCV, ...), through clang_link.sh, which links with
# clang++ -fsanitize=fuzzer,address: for a target that needs most of the project (the experiment-file
# fuzzer plans every task family). The targets' own code is uninstrumented, as ARCHIVES.
#
# builds ${CMAKE_CURRENT_BINARY_DIR}/bin/<name> (target <name>, part of ALL) and adds the ctest `fuzz_<name>` that runs it for
# SMOKE_SECONDS (default PB_FUZZ_SECONDS) with OSS-Fuzz's memory limit (-rss_limit_mb=2560) and a 300 s unit timeout (-timeout=300: planning an experiment file generates its buildings). Sources are
# paths relative to the repository root. Always linked: assimp, OpenCV core/imgproc/imgcodecs, OpenSSL crypto;
# include dirs: the repository root, the generated headers, Eigen, OpenCV. Seed corpus: the test sets
# PB_FUZZ_CORPUS=<build>/tests/fuzz/<name>_corpus, and the target's LLVMFuzzerInitialize is expected to write
# its seeds there (see mesh_loader_fuzzer.cpp); libFuzzer adds what it finds to that folder. Crash artifacts go
# to <build>/tests/fuzz/<name>-crash-*. Longer runs (nightly): -DPB_FUZZ_SECONDS=600, or run the binary directly.
#
# Leak detection is off in the smoke run (-detect_leaks=0 and ASAN_OPTIONS=detect_leaks=0, else LeakSanitizer
# still reports at exit): assimp leaks on some error paths, and a leak is not what the smoke run guards against.
# Throughput is low (tens to hundreds of inputs per second): assimp's OBJ and PLY importers fill a 16 MB stream
# buffer per file, which under ASan means fresh pages every run.

set(PB_FUZZ_SECONDS 5 CACHE STRING "Seconds each libFuzzer smoke test runs under ctest")
option(PB_FUZZ_SMOKE_TESTS "Build the libFuzzer targets with clang and run each briefly under ctest" ON)
if(NOT (PB_BUILD_FUZZERS OR PB_FUZZ_SMOKE_TESTS))
  return()
endif()

find_program(PB_CLANGXX NAMES clang++ clang++-14)
set(PB_FUZZ_AVAILABLE FALSE)
if(PB_CLANGXX)
  # Probe: can clang build and link a trivial libFuzzer target here (needs libclang-rt-14-dev)?
  set(_probe_dir ${CMAKE_CURRENT_BINARY_DIR}/probe)
  file(MAKE_DIRECTORY ${_probe_dir})
  file(WRITE ${_probe_dir}/probe.cpp
    "#include <cstdint>\n#include <cstddef>\nextern \"C\" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }\n")
  execute_process(COMMAND ${PB_CLANGXX} -fsanitize=fuzzer,address ${_probe_dir}/probe.cpp -o ${_probe_dir}/probe
                  RESULT_VARIABLE _probe_rc OUTPUT_QUIET ERROR_VARIABLE _probe_err)
  if(_probe_rc EQUAL 0)
    set(PB_FUZZ_AVAILABLE TRUE)
  else()
    message(STATUS "libFuzzer targets skipped: ${PB_CLANGXX} cannot link -fsanitize=fuzzer (install clang and libclang-rt-14-dev): ${_probe_err}")
  endif()
else()
  message(STATUS "libFuzzer targets skipped: clang++ not found (scripts/setup.sh installs clang)")
endif()

function(pb_add_fuzzer name)
  if(NOT PB_FUZZ_AVAILABLE)
    return()
  endif()
  cmake_parse_arguments(PARSE_ARGV 1 FZ "" "MAX_LEN;SMOKE_SECONDS" "ARCHIVES;LINK;CMAKE_LINK;INCLUDE_DIRS;DEFINES")
  set(sources ${FZ_UNPARSED_ARGUMENTS})
  if(NOT sources)
    message(FATAL_ERROR "pb_add_fuzzer(${name}): no sources")
  endif()
  foreach(src IN LISTS sources)
    if(NOT EXISTS ${PROJECT_SOURCE_DIR}/${src})
      message(WARNING "pb_add_fuzzer(${name}) skipped: ${src} does not exist")
      return()
    endif()
  endforeach()
  if(NOT FZ_SMOKE_SECONDS)
    set(FZ_SMOKE_SECONDS ${PB_FUZZ_SECONDS})
  endif()

  set(flags -std=c++17 -O1 -g -fno-omit-frame-pointer -fsanitize=fuzzer,address -Wno-unused-command-line-argument)
  set(includes ${EIGEN3_INCLUDE_DIR} ${OpenCV_INCLUDE_DIRS} ${FZ_INCLUDE_DIRS})
  set(include_flags -I${PROJECT_SOURCE_DIR} -I${PROJECT_BINARY_DIR}/generated)
  foreach(dir IN LISTS includes)
    if(dir)
      list(APPEND include_flags -isystem ${dir})
    endif()
  endforeach()
  set(define_flags)
  foreach(d IN LISTS FZ_DEFINES)
    list(APPEND define_flags -D${d})
  endforeach()
  set(launcher)
  if(CCACHE_PROGRAM)
    set(launcher ${CCACHE_PROGRAM})
  endif()

  set(obj_dir ${CMAKE_CURRENT_BINARY_DIR}/${name}.dir)
  file(MAKE_DIRECTORY ${obj_dir})
  set(objects)
  foreach(src IN LISTS sources)
    string(REPLACE "/" "_" obj_name ${src})
    set(obj ${obj_dir}/${obj_name}.o)
    add_custom_command(
      OUTPUT ${obj}
      COMMAND ${launcher} ${PB_CLANGXX} ${flags} ${define_flags} ${include_flags} -MD -MF ${obj}.d
              -c ${PROJECT_SOURCE_DIR}/${src} -o ${obj}
      DEPENDS ${PROJECT_SOURCE_DIR}/${src}
      DEPFILE ${obj}.d
      COMMENT "clang++ (libFuzzer, ASan) ${src}"
      COMMAND_EXPAND_LISTS VERBATIM)
    list(APPEND objects ${obj})
  endforeach()

  if(FZ_CMAKE_LINK)
    _pb_fuzzer_cmake_link(${name} "${objects}" "${FZ_CMAKE_LINK}")
  else()
    _pb_fuzzer_custom_link(${name} "${objects}" "${FZ_ARCHIVES}" "${FZ_LINK}")
  endif()
  set(exe ${CMAKE_CURRENT_BINARY_DIR}/bin/${name})
  _pb_fuzzer_smoke_test(${name} ${exe} "${FZ_SMOKE_SECONDS}" "${FZ_MAX_LEN}")
endfunction()

# The fuzzer linked by custom commands: objects, ARCHIVES, LINK (see the top of this file).
function(_pb_fuzzer_custom_link name objects archives links)
  set(flags -fsanitize=fuzzer,address)
  set(libs)
  foreach(archive IN LISTS archives)
    list(APPEND libs $<TARGET_FILE:${archive}>)
  endforeach()
  foreach(lib IN ITEMS assimp::assimp opencv_imgcodecs opencv_imgproc opencv_core OpenSSL::Crypto ${links})
    if(TARGET ${lib})
      list(APPEND libs $<TARGET_LINKER_FILE:${lib}>)
    elseif(lib MATCHES "^-|/")
      list(APPEND libs ${lib})
    else()
      list(APPEND libs -l${lib})
    endif()
  endforeach()
  set(exe ${CMAKE_CURRENT_BINARY_DIR}/bin/${name})  # not beside the target of the same name (ninja)
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/bin)
  add_custom_command(
    OUTPUT ${exe}
    COMMAND ${PB_CLANGXX} ${flags} ${objects} ${libs} -lpthread -o ${exe}
    DEPENDS ${objects} ${archives}
    COMMENT "Linking libFuzzer target ${name}"
    COMMAND_EXPAND_LISTS VERBATIM)
  add_custom_target(${name} ALL DEPENDS ${exe})
endfunction()

# The fuzzer as a CMake executable of `objects` linked against `targets` with clang (CMAKE_LINK).
function(_pb_fuzzer_cmake_link name objects targets)
  set_source_files_properties(${objects} PROPERTIES EXTERNAL_OBJECT TRUE GENERATED TRUE)
  add_executable(${name} ${objects})
  target_link_libraries(${name} PRIVATE ${targets})
  set_target_properties(${name} PROPERTIES
    LINKER_LANGUAGE CXX
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/bin
    RULE_LAUNCH_LINK "${CMAKE_CURRENT_SOURCE_DIR}/clang_link.sh ${PB_CLANGXX}")
endfunction()

# The ctest `fuzz_<name>`: `exe` for `seconds` on its corpus folder.
function(_pb_fuzzer_smoke_test name exe seconds max_len)
  set(corpus ${CMAKE_CURRENT_BINARY_DIR}/${name}_corpus)
  set(args -max_total_time=${seconds} -rss_limit_mb=2560 -timeout=300 -detect_leaks=0
           -print_final_stats=1 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/${name}-)
  if(max_len)
    list(APPEND args -max_len=${max_len})
  endif()
  add_test(NAME fuzz_${name}
           COMMAND ${CMAKE_COMMAND} -E env PB_FUZZ_CORPUS=${corpus} ASAN_OPTIONS=detect_leaks=0
                   ${exe} ${args} ${corpus})
  # The seed corpus runs whole before the timed fuzzing: the experiment files' planning (every size,
  # full included: p05_fig6 builds 7 furnished tours, 29 s a unit instrumented, 76 s on a loaded machine)
  # takes minutes in the instrumented build.
  math(EXPR timeout "${seconds} + 900")
  set_tests_properties(fuzz_${name} PROPERTIES LABELS "fuzz" TIMEOUT ${timeout})
endfunction()

pb_add_fuzzer(mesh_loader_fuzzer
  tests/fuzz/mesh_loader_fuzzer.cpp
  datasets/mesh_io/mesh_loader.cpp
  datasets/mesh_io/isolated_call.cpp
  datasets/mesh_io/prescreen.cpp
  datasets/mesh.cpp
  datasets/core/atomic_file.cpp
  datasets/core/sha256.cpp
  datasets/procedural/mesh_ops.cpp
  ARCHIVES pb_datasets pb_core  # the seed models (procedural CAD library)
  MAX_LEN 65536)

pb_add_fuzzer(cloud_loader_fuzzer tests/fuzz/cloud_loader_fuzzer.cpp datasets/clouds/cloud_header_scan.cpp datasets/clouds/cloud_io.cpp datasets/clouds/cloud_check.cpp datasets/core/atomic_file.cpp datasets/core/data_files.cpp datasets/core/sha256.cpp LINK pcl_io pcl_io_ply pcl_common boost_system INCLUDE_DIRS ${PCL_CONF_INCLUDE_DIR} MAX_LEN 200000)

# The JSON files of a run folder that merge, --resume and compare read back (summary.json, trials/*.json,
# run.json); seeds from tests/fuzz/seeds/run_json and the reports tests' sample reports.
pb_add_fuzzer(run_json_fuzzer
  tests/fuzz/run_json_fuzzer.cpp
  experiments/runner/run_manifest.cpp
  experiments/runner/trial_store.cpp
  reports/json_writer.cpp
  reports/json_value.cpp
  reports/result_model.cpp
  reports/compare.cpp
  tests/reports/sample_report.cpp
  ARCHIVES pb_reports pb_core
  LINK fmt::fmt
  DEFINES "PB_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\""
  MAX_LEN 262144
  SMOKE_SECONDS 5)

# The experiment-file reader: spec, quick merge and every family's planning (no trials run); seeds are
# the repository's experiment files. The families' own code links uninstrumented from pb_experiments.
pb_add_fuzzer(experiment_file_fuzzer
  tests/fuzz/experiment_file_fuzzer.cpp
  experiments/spec/config_node.cpp
  experiments/spec/experiment_spec.cpp
  experiments/protocols/protocol.cpp
  CMAKE_LINK pb_experiments
  DEFINES "PB_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\""
  MAX_LEN 65536
  SMOKE_SECONDS 5)
