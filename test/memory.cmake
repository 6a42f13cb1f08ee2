# Tests of the memory-based approximators (section 3.3.3) and their
# neighbour search; included by test/CMakeLists.txt.
rli_add_test(NAME test_neighbour_grid SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_neighbour_grid.cpp LIBS agents)
rli_add_test(NAME test_instance_based SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_instance_based.cpp LIBS agents)
rli_add_test(NAME test_case_based SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_case_based.cpp LIBS agents)
rli_add_test(NAME test_memory_learning SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_memory_learning.cpp
  LIBS agents environments)
