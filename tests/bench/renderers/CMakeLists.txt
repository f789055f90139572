# textured_render_bench: textured RGB-D views/s of the OSMesa renderer at 640 x 480, one core (issue 15).
add_executable(textured_render_bench textured_render_bench.cpp)
target_link_libraries(textured_render_bench PRIVATE pb_renderers benchmark::benchmark)
