target_sources(experiments_test PRIVATE
  osd_segmentation_test.cpp
  tabletop_bop_test.cpp
  tabletop_own_data_test.cpp
  tabletop_pictures_test.cpp
  tabletop_recognition_test.cpp
  tabletop_symmetry_test.cpp
)
