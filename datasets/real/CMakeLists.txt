# Real-data loaders: mOSD scenes with ground-truth segments, PCL's test clouds. Per-dataset facts are
# in cards/*.json (read at run time from the source tree).
target_sources(pb_datasets PRIVATE
  cards.cpp
  osd.cpp
  pcl_test_clouds.cpp
)
target_link_libraries(pb_datasets PRIVATE nlohmann_json::nlohmann_json)
