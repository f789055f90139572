# p01_recognition_bench: the p01 pipeline (CVFH / VFH + CRH + ICP) recognising one segmented object,
# N = 10, one core (issue 4 "Speed": goal < 100 ms per object).
add_executable(p01_recognition_bench p01_recognition_bench.cpp)
target_link_libraries(p01_recognition_bench PRIVATE pb_methods benchmark::benchmark)
