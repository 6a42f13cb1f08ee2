# The 1996 protocol: Sensation, Action, Agent, Environment, Simulation, and
# the vocabulary the project's classes share (RealVector, VariableRange,
# EnvironmentDescription, TimeLimit, Random).
rli_library(NAME rli_rlinterface EXPORT_NAME rlinterface SOURCES
  agent.h
  environment.h
  environment_description.cpp environment_description.h
  format_number.h
  random.h
  real_vector.h
  sensation.h
  simulation.cpp simulation.h
  time_limit.h
  variable_range.h)
