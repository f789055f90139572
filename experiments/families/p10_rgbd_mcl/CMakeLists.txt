# Paper p10 (Fallon and Leonard, RGB-D MCL in a planar building model): the p10_rgbd_mcl family
# (params, trials, report).
target_sources(pb_experiments PRIVATE
  p10_aggregate.cpp
  p10_map.cpp
  p10_params.cpp
  p10_rgbd_mcl.cpp
)
