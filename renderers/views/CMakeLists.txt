# View sampling (camera poses around an object), depth-image unprojection and 2D ground truth.
target_sources(pb_renderers PRIVATE
  graph_picture.cpp
  view_sampling.cpp
  image_truth.cpp
  unproject.cpp
  organized_cloud.cpp
)
