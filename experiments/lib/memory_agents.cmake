# Options and agent factories of the memory-based approximators; included by
# experiments/CMakeLists.txt (include(lib/memory_agents.cmake OPTIONAL)).
target_sources(experiments_lib PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/memory_agents.cpp ${CMAKE_CURRENT_LIST_DIR}/memory_agents.h)
