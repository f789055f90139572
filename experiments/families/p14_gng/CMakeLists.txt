# Paper p14 (Mueller et al., GNG surface reconstruction): the surface_reconstruction family (params,
# trials, report) and the off-screen network pictures.
target_sources(pb_experiments PRIVATE
  network_picture.cpp
  surface_aggregate.cpp
  surface_params.cpp
  surface_reconstruction.cpp
)
