# View sampling (camera poses around an object) and depth-image unprojection.
target_sources(pb_renderers PRIVATE
  view_sampling.cpp
  unproject.cpp
  organized_cloud.cpp
)
