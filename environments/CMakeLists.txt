add_library(environments STATIC
  double_integrator.cpp double_integrator.h
  pendulum.cpp pendulum.h)
target_link_libraries(environments PUBLIC rlinterface)
