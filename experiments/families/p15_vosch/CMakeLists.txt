# Paper p15 (Kanezaki, Marton, Rusu et al.: VOSCH / ConVOSCH with LSM and SVM): task families for
# Fig. 4 and Tables I-III, and the data generators only this paper needs.
target_sources(pb_experiments PRIVATE
  p15_common.cpp
  p15_rows.cpp
  p15_descriptor_cache.cpp
  p15_synthetic.cpp
  p15_synthetic_noise.cpp
  p15_database.cpp
  p15_turntable.cpp
  p15_novel_views.cpp
  p15_novel_params.cpp
  p15_novel_scene.cpp
  p15_novel_report.cpp
  p15_descriptor_timing.cpp
)
target_link_libraries(pb_experiments PUBLIC pb_scenes)  # MakeTabletopScene (Table III scenes)
