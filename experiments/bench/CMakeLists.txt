# The benchmark suite: `bench` (fast vs naive approximators,
# decision steps per second, the full reproduction's wall time).
# agents/naive_cmac.h (the naive CMAC baseline) is header-only.
string(TOUPPER "${CMAKE_BUILD_TYPE}" RLI_BENCH_BUILD_TYPE)
set(RLI_BENCH_FLAGS "${CMAKE_BUILD_TYPE}: ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${RLI_BENCH_BUILD_TYPE}}")
if(RLI_NATIVE)
  string(APPEND RLI_BENCH_FLAGS " -march=native")
endif()

add_executable(bench bench.cpp bench_agents.h)
target_link_libraries(bench PRIVATE rli::experiments rli_build_options)
target_compile_definitions(bench PRIVATE RLI_BENCH_FLAGS="${RLI_BENCH_FLAGS}")
# The commit the JSON records: the header regenerated at every build (not the
# commit of the last configure).
target_include_directories(bench PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/../generated)
add_dependencies(bench rli_git_commit)

# The cost of a decision step of the memory-based approximators as the memory
# grows (doc/PERFORMANCE.md, "Memory scaling").
add_executable(bench_memory_scaling memory_scaling.cpp)
target_link_libraries(bench_memory_scaling PRIVATE rli::agents rli_build_options)
