# Content-addressed cache for rendered data: keys, verified blobs, size cap and eviction, RenderedView codec.
target_sources(pb_datasets PRIVATE
  cache_key.cpp
  cache_maintenance.cpp
  content_cache.cpp
  view_codec.cpp
)
target_link_libraries(pb_datasets PRIVATE PkgConfig::ZSTD)
