# pb_sequences: the TUM RGB-D folder layout (written and read) as a lazy frame source
# (datasets/core/sequence.h). Sequences rendered through a building are one layer up, in
# renderers/sequences (they render). OpenCV and yaml-cpp stay in the .cpp files.
add_library(pb_sequences STATIC
  tum_folder_source.cpp
  tum_folder_writer.cpp
  tum_images.cpp
  tum_lists.cpp
)
target_link_libraries(pb_sequences PUBLIC pb_datasets pb_trajectories
  PRIVATE nlohmann_json::nlohmann_json yaml-cpp opencv_core opencv_imgproc opencv_imgcodecs)
