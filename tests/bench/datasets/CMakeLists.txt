# sequence_bench: RenderedSequence frames/s along a floor tour (render + Kinect noise), one core.
add_executable(sequence_bench sequence_bench.cpp)
target_link_libraries(sequence_bench PRIVATE pb_sequences benchmark::benchmark)
