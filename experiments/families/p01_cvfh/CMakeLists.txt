# Paper p01 (Aldoma, Vincze, Rusu) task families: table-top recognition (Table I, randomized,
# occlusion sweep, YCB: params, models, scene, recognition of one scene, rows, report) and real-data
# segmentation scoring (OSD).
target_sources(pb_experiments PRIVATE
  osd_scene_plan.cpp
  osd_segmentation.cpp
  osd_segmenters.cpp
  tabletop_aggregate.cpp
  tabletop_bop.cpp
  tabletop_models.cpp
  tabletop_params.cpp
  tabletop_pictures.cpp
  tabletop_recognition.cpp
  tabletop_rows.cpp
  tabletop_scene.cpp
  tabletop_scoring.cpp
  tabletop_vsd.cpp
)
target_link_libraries(pb_experiments PUBLIC pb_scenes)
