# View sampling (camera poses around an object) and depth-image unprojection.
target_sources(pb_renderers PRIVATE
  graph_picture.cpp
  view_sampling.cpp
  unproject.cpp
  organized_cloud.cpp
)
