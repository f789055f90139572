# p07_odufinder_bench: issue 22's Speed list on one core (catalogue build, small build with SIFT, the
# clusters of a 640x480 frame against 3500 images, a frame with SIFT). Run:
# build/tests/bench/p07_odufinder/p07_odufinder_bench (the catalogue build alone takes ~1-3 min).
add_executable(p07_odufinder_bench p07_odufinder_bench.cpp)
target_link_libraries(p07_odufinder_bench PRIVATE pb_methods opencv_core opencv_imgproc opencv_features2d benchmark::benchmark Threads::Threads)
