# End-to-end: `reproduce --quick` produces every output file, and summary.json has the documented keys.
rli_add_test(NAME test_reproduce_quick SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_reproduce_quick.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(test_reproduce_quick PRIVATE
  REPRODUCE_BINARY="$<TARGET_FILE:reproduce>" QUICK_RESULTS="${CMAKE_CURRENT_BINARY_DIR}/quick_results")
add_dependencies(test_reproduce_quick reproduce)
