# Paper p14 (Mueller et al., GNG surface reconstruction): the surface_reconstruction family, its
# ground-truth surface metrics and the off-screen network pictures.
target_sources(pb_experiments PRIVATE
  network_picture.cpp
  surface_metrics.cpp
  surface_reconstruction.cpp
)
