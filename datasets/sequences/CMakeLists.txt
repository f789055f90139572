# pb_sequences: sensor sequences as lazy frame sources (datasets/core/sequence.h): RGB-D (+ laser,
# odometry) rendered along a trajectory through a building, and the TUM RGB-D folder layout (written
# and read). Above pb_worlds and pb_renderers (it renders); OpenCV and yaml-cpp stay in the .cpp files.
add_library(pb_sequences STATIC
  rendered_sequence.cpp
  tum_folder_source.cpp
  tum_folder_writer.cpp
  tum_images.cpp
  tum_lists.cpp
)
target_link_libraries(pb_sequences PUBLIC pb_worlds pb_renderers pb_trajectories
  PRIVATE nlohmann_json::nlohmann_json yaml-cpp opencv_core opencv_imgproc opencv_imgcodecs)
