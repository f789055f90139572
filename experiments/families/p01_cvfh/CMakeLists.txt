# Paper p01 (Aldoma, Vincze, Rusu) task families: table-top recognition (Table I, randomized,
# occlusion sweep, YCB) and real-data segmentation scoring (OSD).
target_sources(pb_experiments PRIVATE
  osd_segmentation.cpp
  tabletop_recognition.cpp
)
target_link_libraries(pb_experiments PUBLIC pb_scenes)
