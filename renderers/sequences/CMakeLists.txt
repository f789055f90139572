# pb_rendered_sequences: Kinect RGB-D (+ laser, odometry) sequences rendered along a trajectory through
# a procedural building, as lazy frame sources (datasets/core/sequence.h). Its own library above
# pb_renderers and pb_worlds, so that the renderer itself does not link the worlds.
add_library(pb_rendered_sequences STATIC rendered_sequence.cpp)
target_link_libraries(pb_rendered_sequences PUBLIC pb_renderers pb_worlds pb_trajectories
  PRIVATE nlohmann_json::nlohmann_json)
