# Paper p10: Fallon and Leonard 2012, RGB-D Monte Carlo localization in a planar building model.
target_sources(pb_methods PRIVATE
  likelihood.cpp
  map_likelihoods.cpp
  map_size.cpp
  p10_localizer.cpp
  particle_filter.cpp
  plane_extraction.cpp
  plane_merging.cpp
  planes.cpp
)
# OctoMap for the map-size comparison (map_size.cpp only).
target_link_libraries(pb_methods PRIVATE octomap)
