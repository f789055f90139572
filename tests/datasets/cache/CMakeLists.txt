target_sources(datasets_test PRIVATE
  cache_maintenance_test.cpp
  content_cache_test.cpp
  view_codec_test.cpp
)
