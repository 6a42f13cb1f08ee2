# Tests of the statistics, reporting and plotting module (experiments/report).
rli_add_test(NAME test_statistics
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_statistics.cpp
  LIBS rli_report
  LABELS report)
rli_add_test(NAME test_report
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_report.cpp
  LIBS rli_report
  LABELS report)

# make_report as a smoke test: --help succeeds, a missing folder fails cleanly.
add_test(NAME make_report_help COMMAND make_report --help)
add_test(NAME make_report_missing_folder COMMAND make_report --results ${CMAKE_CURRENT_BINARY_DIR}/no_such_results)
set_tests_properties(make_report_help make_report_missing_folder PROPERTIES LABELS report)
set_tests_properties(make_report_missing_folder PROPERTIES WILL_FAIL TRUE)
