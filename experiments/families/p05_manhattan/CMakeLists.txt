# Paper p05 (Olufs and Vincze 2011, Manhattan frame from normals): the p05_manhattan family
# (params, trials, report).
target_sources(pb_experiments PRIVATE
  p05_aggregate.cpp
  p05_manhattan.cpp
  p05_params.cpp
)
