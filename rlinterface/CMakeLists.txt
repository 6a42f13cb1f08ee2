add_library(rlinterface STATIC
  simulation.cpp
  simulation.h
  agent.h
  environment.h
  sensation.h
  real_vector.h
  random.h
  variable_range.h)
target_include_directories(rlinterface PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rlinterface PUBLIC rli_options)
