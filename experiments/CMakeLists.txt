# The experiment layer: the experiment library (configuration, registration,
# runner, outputs, resume, saved agents: rli::experiments), the report
# (rli::report), then the generic main and one preset main per experiment.
add_subdirectory(report)

rli_library(NAME rli_experiments EXPORT_NAME experiments SOURCES
  lib/agent_file.cpp lib/agent_file.h
  lib/builtin_registrations.cpp
  lib/cli.cpp lib/cli.h
  lib/cmac_options.cpp lib/cmac_options.h
  lib/config.cpp lib/config.h
  lib/checkpoint.cpp lib/checkpoint.h
  lib/experiment_main.cpp lib/experiment_main.h
  lib/factory.cpp lib/factory.h
  lib/interrupt.cpp lib/interrupt.h
  lib/main_job.cpp lib/main_job.h
  lib/memory_agents.cpp lib/memory_agents.h
  lib/optimal_baseline.cpp lib/optimal_baseline.h
  lib/optimal_control.cpp lib/optimal_control.h
  lib/optimal_results.cpp lib/optimal_results.h
  lib/state_grid.cpp lib/state_grid.h
  lib/suite_configurations.cpp lib/suite_configurations.h
  lib/options.cpp lib/options.h
  lib/output_file.cpp lib/output_file.h
  lib/paper_configurations.cpp lib/paper_configurations.h
  lib/plan_run.cpp lib/plan_run.h
  lib/progress.cpp lib/progress.h
  lib/registry.cpp lib/registry.h
  lib/results_io.cpp lib/results_io.h
  lib/runner.cpp lib/runner.h
  lib/text.cpp lib/text.h)
# Two unity batches of about equal compile time (one per core of a 2-core
# machine; sorted by name, the first 16 sources took 25 s and the rest 14 s).
if(RLI_UNITY_BUILD)
  set_target_properties(rli_experiments PROPERTIES UNITY_BUILD_MODE GROUP)
  set_source_files_properties(lib/builtin_registrations.cpp lib/config.cpp lib/plan_run.cpp
    lib/optimal_results.cpp lib/agent_file.cpp lib/cli.cpp lib/cmac_options.cpp lib/factory.cpp
    lib/interrupt.cpp lib/state_grid.cpp lib/text.cpp lib/registry.cpp PROPERTIES UNITY_GROUP first)
  set_source_files_properties(lib/experiment_main.cpp lib/main_job.cpp lib/results_io.cpp
    lib/checkpoint.cpp lib/options.cpp lib/memory_agents.cpp lib/runner.cpp lib/optimal_baseline.cpp
    lib/optimal_control.cpp lib/paper_configurations.cpp lib/output_file.cpp lib/progress.cpp
    lib/suite_configurations.cpp PROPERTIES UNITY_GROUP second)
endif()
target_link_libraries(rli_experiments PUBLIC rli::agents rli::environments rli::rlinterface rli::report
  Boost::program_options nlohmann_json::nlohmann_json Threads::Threads)
# Where the paper's INI files are: this source tree, else the installed copy
# (RLI_CONFIG_DIR in the environment overrides both).
target_compile_definitions(rli_experiments PRIVATE
  RLI_SOURCE_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/configs"
  RLI_INSTALLED_CONFIG_DIR="${CMAKE_INSTALL_FULL_DATADIR}/rli/configs")
# The commit a result was produced from, recorded in summary.json: regenerated
# at every build, rewritten only when it changes.
add_custom_target(rli_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/generated/git_commit.h
          -P ${CMAKE_CURRENT_SOURCE_DIR}/lib/git_commit.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/git_commit.h)
add_dependencies(rli_experiments rli_git_commit)
target_include_directories(rli_experiments PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

# The sweep over a parameter grid (doc/SWEEPS.md) in a library of its own:
# the main jobs do not sweep, so `make run` does not compile it.
rli_library(NAME rli_sweep EXPORT_NAME sweep SOURCES
  lib/sweep_figures.cpp lib/sweep_figures.h
  lib/sweep_grid.cpp lib/sweep_grid.h
  lib/sweep_journal.cpp lib/sweep_journal.h
  lib/sweep_main.cpp lib/sweep_main.h
  lib/sweep_scheduler.cpp lib/sweep_scheduler.h)
target_link_libraries(rli_sweep PUBLIC rli::experiments)

foreach(main experiment lqr double_integrator_cmac pendulum_cmac double_integrator_instance_based
    double_integrator_case_based pendulum_case_based pendulum_instance_based reproduce optimal suite
    adaptive_comparison)
  add_executable(${main} ${main}.cpp)
  target_link_libraries(${main} PRIVATE rli::experiments rli_build_options)
endforeach()

# The sweep: MPI is optional and linked into this program only (never into
# rli::experiments or the package); without it the sweep runs on threads.
option(RLI_WITH_MPI "Build the sweep with MPI when an MPI library is found" ON)
add_executable(sweep sweep.cpp)
target_link_libraries(sweep PRIVATE rli::sweep rli_build_options)
if(RLI_WITH_MPI)
  set(MPI_CXX_SKIP_MPICXX ON)  # the C API only: no deprecated C++ bindings
  find_package(MPI COMPONENTS CXX)
endif()
if(MPI_CXX_FOUND)
  target_sources(sweep PRIVATE lib/sweep_mpi.cpp lib/sweep_mpi.h)
  target_link_libraries(sweep PRIVATE MPI::MPI_CXX)
  target_compile_definitions(sweep PRIVATE RLI_HAVE_MPI)
endif()

add_subdirectory(bench)
