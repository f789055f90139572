# reports_test: unit tests of pb_reports (CSV/JSON text, readers, HTML escaping, compare verdicts).
add_executable(reports_test
  sample_report.cpp
  text_format_test.cpp
  csv_writer_test.cpp
  json_writer_test.cpp
  html_writer_test.cpp
  gallery_test.cpp
  compare_test.cpp
  gap_audit_test.cpp
  paper_claims_test.cpp
)
target_link_libraries(reports_test PRIVATE pb_reports GTest::gtest_main)
gtest_discover_tests(reports_test DISCOVERY_TIMEOUT 120)

# Headless-browser check of generated reports: write_sample_report writes a report with every figure
# type, an index with history and a compare.html; check_report_in_browser.js opens them in Debian's
# chromium through playwright-core (reports/assets devDependency) and fails on any console/page error,
# a chart container without a rendered <svg>/<canvas>, a report or index without its size banner or
# verdicts, a quick run's published rows not greyed, or a number with more than four significant digits,
# a report whose metrics have no method x metric table, or a head-to-head section without its p-value
# columns, or an image that does not load. A report's claims are checked against its summary.json (no
# Claims table where it lists none); tests/integration/real_report_browser_test.sh runs the same check
# on reports the CLI generates. Exit code 77 = skipped (no node/chromium/playwright-core).
add_executable(write_sample_report write_sample_report.cpp sample_report.cpp)
target_link_libraries(write_sample_report PRIVATE pb_reports)
set(PB_SAMPLE_REPORT_DIR ${CMAKE_CURRENT_BINARY_DIR}/sample_report_out)
add_test(NAME reports_write_sample_report COMMAND write_sample_report ${PB_SAMPLE_REPORT_DIR})
set_tests_properties(reports_write_sample_report PROPERTIES FIXTURES_SETUP pb_sample_report)
find_program(PB_NODE_EXECUTABLE NAMES node nodejs)
find_program(PB_CHROMIUM_EXECUTABLE NAMES chromium chromium-browser)
set(_pb_chromium /usr/bin/chromium)
if(PB_CHROMIUM_EXECUTABLE)
  set(_pb_chromium ${PB_CHROMIUM_EXECUTABLE})
endif()
if(PB_NODE_EXECUTABLE)
  add_test(NAME reports_browser_check
           COMMAND ${PB_NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_report_in_browser.js
                   --assets ${PB_CHART_ASSETS_DIR}
                   --chromium ${_pb_chromium}
                   ${PB_SAMPLE_REPORT_DIR}/sample_all_figures/report.html
                   ${PB_SAMPLE_REPORT_DIR}/sample_quick/report.html
                   ${PB_SAMPLE_REPORT_DIR}/sample_head_to_head/report.html
                   ${PB_SAMPLE_REPORT_DIR}/index.html
                   ${PB_SAMPLE_REPORT_DIR}/compare.html)
else()
  add_test(NAME reports_browser_check COMMAND write_sample_report --skip "node not found: install nodejs (scripts/setup.sh)")
endif()
set_tests_properties(reports_browser_check PROPERTIES FIXTURES_REQUIRED pb_sample_report SKIP_RETURN_CODE 77
                     TIMEOUT 180)
