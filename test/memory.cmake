# Tests of the memory-based approximators (section 3.3.3) and their
# neighbour search; included by test/CMakeLists.txt.
rli_add_test(NAME test_neighbour_grid SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_neighbour_grid.cpp LIBS agents)
rli_add_test(NAME test_instance_based SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_instance_based.cpp LIBS agents)
rli_add_test(NAME test_case_based SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_case_based.cpp LIBS agents)
rli_add_test(NAME test_memory_learning SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_memory_learning.cpp
  LIBS agents environments)
if(TARGET experiments_lib)
  rli_add_test(NAME test_memory_agents SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_memory_agents.cpp
    LIBS experiments_lib)
endif()
# Not a test: times the neighbour searches on whole learning runs
# (doc/MEMORY_BASED.md, "neighbour search").
add_executable(bench_memory_search ${CMAKE_CURRENT_SOURCE_DIR}/bench_memory_search.cpp)
target_link_libraries(bench_memory_search PRIVATE agents environments rli_options)
