# BOP-format data set I/O (thodan/bop_toolkit docs/bop_datasets_format.md). OpenCV and nlohmann_json
# stay inside bop_io.cpp (bop_io_internal.h exposes neither).
target_sources(pb_datasets PRIVATE
  bop_io.cpp
  bop_models.cpp
  bop_reader.cpp
  bop_writer.cpp
)
target_link_libraries(pb_datasets PRIVATE nlohmann_json::nlohmann_json opencv_core opencv_imgcodecs)
