# Paper p04 (edgelet constellations): the p04_edgelet_detection family (params, trials, report).
target_sources(pb_experiments PRIVATE
  p04_aggregate.cpp
  p04_clusters.cpp
  p04_clusters_params.cpp
  p04_detection.cpp
  p04_params.cpp
  p04_recall_stages.cpp
  p04_osd.cpp
  p04_scenes.cpp
  p04_timing.cpp
  p04_timing_aggregate.cpp
  p04_timing_budget.cpp
  p04_timing_clips.cpp
  p04_timing_family.cpp
  p04_timing_first_detection.cpp
  p04_timing_params.cpp
)
