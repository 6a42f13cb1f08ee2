# The benchmark suite's tests (issue 6): fast vs naive approximators give
# bit-identical per-trial results, and the benchmark runs in smoke mode
# (no timing assertions). Included by test/CMakeLists.txt.
rli_add_test(NAME test_naive_equivalence SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_naive_equivalence.cpp
  LIBS experiments_lib)
if(TARGET bench)
  add_test(NAME bench_smoke COMMAND bench --smoke --output ${CMAKE_CURRENT_BINARY_DIR}/bench_smoke.json)
endif()
