add_library(agents STATIC
  active_traces.h
  learned_state.h
  mix64.h
  approximator.h
  candidate_actions.cpp candidate_actions.h
  cmac.cpp cmac.h
  lqr_agent.cpp lqr_agent.h
  riccati.cpp riccati.h
  sarsa_agent.h sarsa_parameters.cpp
  skewing.cpp skewing.h)
target_link_libraries(agents PUBLIC rlinterface Eigen3::Eigen)
include(${CMAKE_CURRENT_SOURCE_DIR}/memory_based.cmake OPTIONAL)
