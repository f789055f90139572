# Content-addressed cache for rendered data: keys, verified blobs, RenderedView codec.
target_sources(pb_datasets PRIVATE
  cache_key.cpp
  content_cache.cpp
  view_codec.cpp
)
