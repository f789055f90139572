# Tests mirror the source tree: one executable per module keeps link time low on 2 cores.
add_subdirectory(datasets)
add_subdirectory(renderers)
