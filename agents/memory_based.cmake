# The memory-based function approximators (section 3.3.3): instance-based,
# case-based and their neighbour search. Included by agents/CMakeLists.txt.
target_sources(agents PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/case_based.cpp ${CMAKE_CURRENT_LIST_DIR}/case_based.h
  ${CMAKE_CURRENT_LIST_DIR}/instance_based.cpp ${CMAKE_CURRENT_LIST_DIR}/instance_based.h
  ${CMAKE_CURRENT_LIST_DIR}/memory_kernel.h
  ${CMAKE_CURRENT_LIST_DIR}/neighbour_grid.cpp ${CMAKE_CURRENT_LIST_DIR}/neighbour_grid.h)
