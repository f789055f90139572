target_sources(datasets_test PRIVATE
  content_cache_test.cpp
)
