# Tests of the statistics, reporting and plotting module (experiments/report).
rli_add_test(NAME test_statistics
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_statistics.cpp
  LIBS rli_report
  LABELS report)
rli_add_test(NAME test_report
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_report.cpp
  LIBS rli_report
  LABELS report)
