# Paper p14 (Mueller et al., GNG surface reconstruction): the surface_reconstruction family (params,
# trials, report).
target_sources(pb_experiments PRIVATE
  surface_aggregate.cpp
  surface_params.cpp
  surface_reconstruction.cpp
)
