# The experiment layer: shared runner/config/output code, then one main per experiment.
set(RLI_CONFIG_DIR ${CMAKE_CURRENT_SOURCE_DIR}/configs)

add_library(experiments_lib STATIC
  lib/agent_factory.h
  lib/agent_file.cpp lib/agent_file.h
  lib/cli.cpp lib/cli.h
  lib/config.cpp lib/config.h
  lib/checkpoint.cpp lib/checkpoint.h
  lib/experiment_main.cpp lib/experiment_main.h
  lib/factory.cpp lib/factory.h
  lib/interrupt.cpp lib/interrupt.h
  lib/output_file.cpp lib/output_file.h
  lib/paper_configurations.cpp lib/paper_configurations.h
  lib/progress.cpp lib/progress.h
  lib/results_io.cpp lib/results_io.h
  lib/runner.cpp lib/runner.h)
target_include_directories(experiments_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(experiments_lib PUBLIC agents environments rlinterface Boost::program_options
  nlohmann_json::nlohmann_json Threads::Threads rli_report)
include(${CMAKE_CURRENT_SOURCE_DIR}/lib/memory_agents.cmake OPTIONAL)
# The commit a result was produced from, recorded in summary.json: regenerated
# at every build, rewritten only when it changes.
add_custom_target(rli_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/generated/git_commit.h
          -P ${CMAKE_CURRENT_SOURCE_DIR}/lib/git_commit.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/git_commit.h)
add_dependencies(experiments_lib rli_git_commit)
target_include_directories(experiments_lib PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

add_subdirectory(report)
target_compile_definitions(experiments_lib PUBLIC RLI_CONFIG_DIR="${RLI_CONFIG_DIR}")

add_executable(lqr lqr.cpp)
target_link_libraries(lqr PRIVATE experiments_lib)

foreach(main double_integrator_cmac pendulum_cmac double_integrator_instance_based
    double_integrator_case_based pendulum_case_based pendulum_instance_based reproduce)
  add_executable(${main} ${main}.cpp)
  target_link_libraries(${main} PRIVATE experiments_lib)
endforeach()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
