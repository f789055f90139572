# textured_render_bench: textured RGB-D views/s of the OSMesa renderer at 640 x 480, one core (issue 15).
add_executable(textured_render_bench textured_render_bench.cpp)
target_link_libraries(textured_render_bench PRIVATE pb_renderers pb_bench_main)
# culling_bench: building-floor RGB-D and depth-only views/s with and without frustum culling (issue 14).
add_executable(culling_bench culling_bench.cpp)
target_link_libraries(culling_bench PRIVATE pb_renderers pb_worlds pb_lod pb_bench_main)
# lod_bench: the YCB mustard bottle's 80 training views at 150x150, full mesh vs picked level of detail (issue 14).
add_executable(lod_bench lod_bench.cpp)
target_link_libraries(lod_bench PRIVATE pb_renderers pb_lod pb_bench_main)
# sequence_bench: RenderedSequence frames/s along a floor tour (render + Kinect noise), one core.
add_executable(sequence_bench sequence_bench.cpp)
target_link_libraries(sequence_bench PRIVATE pb_rendered_sequences pb_bench_main)
