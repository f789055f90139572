# Paper p05 (Olufs and Vincze 2011, Manhattan frame from normals): the p05_manhattan family (Fig. 8,
# the clutter sweep) and the p05_normals family (Fig. 3): params, trials, reports.
target_sources(pb_experiments PRIVATE
  p05_aggregate.cpp
  p05_manhattan.cpp
  p05_normals.cpp
  p05_normals_aggregate.cpp
  p05_normals_params.cpp
  p05_params.cpp
  p05_sequences.cpp
)
