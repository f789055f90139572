target_sources(datasets_test PRIVATE
  bop_roundtrip_test.cpp
)
target_link_libraries(datasets_test PRIVATE nlohmann_json::nlohmann_json)
