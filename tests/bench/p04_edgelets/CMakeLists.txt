# p04_edgelets_bench: edgelet extraction (LSD, FLD) on 640x480, search, ICE, training on 80 views; one core.
add_executable(p04_edgelets_bench p04_edgelets_bench.cpp)
target_link_libraries(p04_edgelets_bench PRIVATE pb_methods opencv_core opencv_imgproc benchmark::benchmark)
