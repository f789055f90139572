#!/bin/sh
# Link launcher (CMake RULE_LAUNCH_LINK) of the fuzz targets that CMake links against our g++-built
# libraries: CMake runs "clang_link.sh <clang++> <c++ compiler> <link arguments...>"; this drops the
# compiler and links with clang++ and libFuzzer + ASan instead (same libstdc++, so the g++-built
# archives link as they are).
clang=$1
shift 2
exec "$clang" -fsanitize=fuzzer,address "$@"
