# Paper p03 (CAD-trained LIDAR classifier): the family and its stand-in data (field segments scanned by
# the HDL-64E model along a street, CAD templates from 8 yaws).
target_sources(pb_experiments PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/lidar_segments.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/p03_aggregate.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/p03_lidar_family.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/p03_paper_tables.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/p03_params.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/urban_models.cpp
)
