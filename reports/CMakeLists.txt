# pb_reports: result model, CSV/JSON/HTML writers and readers, regression compare, nightly history.
# Depends only on the result model, the core utilities (pb_core: Status, atomic files, SHA-256),
# nlohmann_json and fmt -- never on pb_datasets or later modules (DESIGN.md "Dependencies point one way").
add_library(pb_reports STATIC
  result_model.cpp
  gap_audit.cpp
  json_value.cpp
  text_format.cpp
  file_io.cpp
  csv_writer.cpp
  json_writer.cpp
  json_reader.cpp
  history.cpp
  html_writer.cpp
  html_parts.cpp
  chart_specs.cpp
  metric_tables.cpp
  head_to_head_html.cpp
  gallery_html.cpp
  index_html.cpp
  paper_claims.cpp
  report_writer.cpp
  compare.cpp
  data_compare.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/chart_assets_data.cpp
)
target_link_libraries(pb_reports PUBLIC pb_core nlohmann_json::nlohmann_json fmt::fmt)

# The chart library (reports/assets/node_modules, installed by `npm ci`) is embedded at build time as
# raw string literals, so report.html is self-contained wherever perceptbench runs. The generator runs
# on every build (cheap) and rewrites the .cpp only when its content changed.
set(PB_CHART_ASSETS_DIR ${CMAKE_CURRENT_SOURCE_DIR}/assets/node_modules CACHE PATH
    "node_modules folder holding vega, vega-lite and vega-embed")
add_custom_target(pb_chart_assets
  COMMAND ${CMAKE_COMMAND} -DASSETS_DIR=${PB_CHART_ASSETS_DIR}
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/chart_assets_data.cpp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_chart_assets.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/chart_assets_data.cpp
  COMMENT "Embedding the chart library into pb_reports"
  VERBATIM)
add_dependencies(pb_reports pb_chart_assets)
