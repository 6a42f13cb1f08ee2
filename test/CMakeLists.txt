# Each test is one Boost.Test executable registered with CTest.
# rli_add_test(NAME name SOURCES a.cpp ... LIBS lib ... [LABELS l ...])
function(rli_add_test)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} Boost::unit_test_framework rli_build_options)
  target_compile_definitions(${T_NAME} PRIVATE BOOST_TEST_DYN_LINK)
  target_include_directories(${T_NAME} PRIVATE ${PROJECT_SOURCE_DIR}/test)  # support/
  add_test(NAME ${T_NAME} COMMAND ${T_NAME})
  if(T_LABELS)
    set_tests_properties(${T_NAME} PROPERTIES LABELS "${T_LABELS}")
  endif()
endfunction()
set(T ${CMAKE_CURRENT_SOURCE_DIR})

# The libraries: the protocol, the conformance suite, environments, agents.
rli_add_test(NAME test_simulation SOURCES ${T}/test_simulation.cpp LIBS rli::rlinterface)
rli_add_test(NAME test_conformance SOURCES ${T}/test_conformance.cpp LIBS rli::testing rli::environments)
rli_add_test(NAME test_environments SOURCES ${T}/test_environments.cpp LIBS rli::environments)
rli_add_test(NAME test_classic_control SOURCES ${T}/test_classic_control.cpp
  LIBS rli::agents rli::environments rli::testing)
rli_add_test(NAME test_lqr SOURCES ${T}/test_lqr.cpp LIBS rli::agents rli::environments)
rli_add_test(NAME test_cmac SOURCES ${T}/test_cmac.cpp LIBS rli::agents)
rli_add_test(NAME test_skewing SOURCES ${T}/test_skewing.cpp LIBS rli::agents)
rli_add_test(NAME test_adaptive_skewing SOURCES ${T}/test_adaptive_skewing.cpp LIBS rli::agents rli::environments)
rli_add_test(NAME test_sarsa SOURCES ${T}/test_sarsa.cpp LIBS rli::agents)
rli_add_test(NAME test_neighbour_grid SOURCES ${T}/test_neighbour_grid.cpp LIBS rli::agents)
rli_add_test(NAME test_instance_based SOURCES ${T}/test_instance_based.cpp LIBS rli::agents)
rli_add_test(NAME test_case_based SOURCES ${T}/test_case_based.cpp LIBS rli::agents)
rli_add_test(NAME test_case_memory SOURCES ${T}/test_case_memory.cpp LIBS rli::agents)
rli_add_test(NAME test_memory_learning SOURCES ${T}/test_memory_learning.cpp LIBS rli::agents rli::environments)
rli_add_test(NAME test_agent_conformance SOURCES ${T}/test_agent_conformance.cpp
  LIBS rli::agents rli::environments rli::testing)
# Not a test: times the neighbour searches on whole learning runs
# (doc/MEMORY_BASED.md, "neighbour search").
add_executable(bench_memory_search ${T}/bench_memory_search.cpp)
target_link_libraries(bench_memory_search PRIVATE rli::agents rli::environments rli_build_options)
target_include_directories(bench_memory_search PRIVATE ${T})

# The package as a user sees it: installed and found with find_package, and
# as an add_subdirectory subproject (test/package/).
# A sanitized build installs sanitized libraries: the user's programs then link the runtime too.
set(rli_user_link_flags "")
if(RLI_SANITIZE)
  set(rli_user_link_flags "-fsanitize=address,undefined")
endif()
add_test(NAME package_install COMMAND bash ${T}/package/check_install.sh ${PROJECT_BINARY_DIR}
  ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/package_install ${CMAKE_CXX_COMPILER} "${rli_user_link_flags}")
add_test(NAME package_subproject COMMAND bash ${T}/package/check_subproject.sh ${PROJECT_SOURCE_DIR}
  ${CMAKE_CURRENT_BINARY_DIR}/package_subproject ${CMAKE_CXX_COMPILER})
set_tests_properties(package_install package_subproject PROPERTIES LABELS package TIMEOUT 900)

if(NOT RLI_BUILD_EXPERIMENTS)
  return()
endif()

# The experiment layer.
rli_add_test(NAME test_runner SOURCES ${T}/test_runner.cpp LIBS rli::experiments)
rli_add_test(NAME test_adaptive_experiment SOURCES ${T}/test_adaptive_experiment.cpp LIBS rli::experiments)
add_test(NAME adaptive_comparison_quick COMMAND bash ${T}/test_adaptive_comparison.sh $<TARGET_FILE:adaptive_comparison>)
set_tests_properties(adaptive_comparison_quick PROPERTIES TIMEOUT 600)
rli_add_test(NAME test_agent_file SOURCES ${T}/test_agent_file.cpp LIBS rli::experiments)
rli_add_test(NAME test_memory_agents SOURCES ${T}/test_memory_agents.cpp LIBS rli::experiments)
rli_add_test(NAME test_registry SOURCES ${T}/test_registry.cpp LIBS rli::experiments)
rli_add_test(NAME test_classic_control_configs SOURCES ${T}/test_classic_control_configs.cpp LIBS rli::experiments)
rli_add_test(NAME test_text SOURCES ${T}/test_text.cpp LIBS rli::experiments)
# The dynamic-programming optimum against the Riccati solutions and fixed policies.
rli_add_test(NAME test_optimal SOURCES ${T}/test_optimal.cpp LIBS rli::experiments)
add_test(NAME optimal_bad_input COMMAND bash ${T}/test_optimal_bad_input.sh $<TARGET_FILE:optimal>)
set_tests_properties(optimal_bad_input PROPERTIES LABELS robustness TIMEOUT 120)
rli_add_test(NAME test_sweep_grid SOURCES ${T}/test_sweep_grid.cpp LIBS rli::sweep)

# Fast and naive approximators give bit-identical per-trial results, and the
# benchmark runs in smoke mode (no timing assertions).
rli_add_test(NAME test_naive_equivalence SOURCES ${T}/test_naive_equivalence.cpp LIBS rli::experiments)
add_test(NAME bench_smoke COMMAND bench --smoke --output ${CMAKE_CURRENT_BINARY_DIR}/bench_smoke.json)
add_test(NAME count_instructions COMMAND sh ${T}/test_count_instructions.sh
  ${PROJECT_SOURCE_DIR}/experiments/bench/count_instructions.sh $<TARGET_FILE:reproduce>)
set_tests_properties(count_instructions PROPERTIES SKIP_RETURN_CODE 77 LABELS slow TIMEOUT 300)
add_test(NAME bench_memory_scaling_smoke COMMAND bench_memory_scaling --smoke
  --output ${CMAKE_CURRENT_BINARY_DIR}/bench_memory_scaling_smoke.csv)
add_test(NAME bench_memory_scaling_bad_steps COMMAND bench_memory_scaling --steps 0)
set_tests_properties(bench_memory_scaling_bad_steps PROPERTIES PASS_REGULAR_EXPRESSION "--steps = 0 is out of range; accepted: 1 to 10000000")

# Statistics, reporting and plotting (experiments/report).
rli_add_test(NAME test_statistics SOURCES ${T}/test_statistics.cpp LIBS rli::report LABELS report)
rli_add_test(NAME test_report SOURCES ${T}/test_report.cpp LIBS rli::report LABELS report)
rli_add_test(NAME test_learning_curves SOURCES ${T}/test_learning_curves.cpp LIBS rli::report LABELS report)
rli_add_test(NAME test_suite_report SOURCES ${T}/test_suite_report.cpp LIBS rli::report LABELS report)
# make_report as a smoke test: --help succeeds, a missing folder fails cleanly.
add_test(NAME make_report_help COMMAND make_report --help)
add_test(NAME make_report_missing_folder COMMAND make_report --results ${CMAKE_CURRENT_BINARY_DIR}/no_such_results)
set_tests_properties(make_report_help make_report_missing_folder PROPERTIES LABELS report)
set_tests_properties(make_report_missing_folder PROPERTIES WILL_FAIL TRUE)

# Robustness (doc/ROBUSTNESS.md): bad input, interrupted and resumed runs,
# divergence. Shell scripts that run the built mains.
add_test(NAME robustness_bad_input COMMAND bash ${T}/test_bad_input.sh $<TARGET_FILE:double_integrator_cmac>)
add_test(NAME robustness_resume COMMAND bash ${T}/test_resume.sh $<TARGET_FILE:pendulum_cmac>)
add_test(NAME robustness_divergence COMMAND bash ${T}/test_divergence.sh $<TARGET_FILE:double_integrator_cmac>)
set_tests_properties(robustness_bad_input robustness_resume robustness_divergence PROPERTIES
  LABELS robustness TIMEOUT 600)

# End-to-end: `reproduce --quick` produces every output file, and summary.json has the documented keys.
rli_add_test(NAME test_reproduce_quick SOURCES ${T}/test_reproduce_quick.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(test_reproduce_quick PRIVATE
  REPRODUCE_BINARY="$<TARGET_FILE:reproduce>" QUICK_RESULTS="${CMAKE_CURRENT_BINARY_DIR}/quick_results"
  PENDULUM_CASE_BASED_BINARY="$<TARGET_FILE:pendulum_case_based>"
  DOUBLE_INTEGRATOR_CMAC_BINARY="$<TARGET_FILE:double_integrator_cmac>")
add_dependencies(test_reproduce_quick reproduce pendulum_case_based double_integrator_cmac)

# API documentation (doc/Doxyfile, `make doc`): doxygen over the public headers
# of rlinterface/, agents/ and environments/ must print no warning, e.g. for an
# undocumented public member. Skipped where doxygen is missing
# (.ci/install-deps.sh installs it).
find_program(DOXYGEN_EXECUTABLE doxygen)
if(DOXYGEN_EXECUTABLE)
  add_test(NAME api_docs COMMAND sh ${T}/check_docs.sh ${CMAKE_CURRENT_BINARY_DIR}/api_docs)
  set_tests_properties(api_docs PROPERTIES LABELS docs ENVIRONMENT "DOXYGEN=${DOXYGEN_EXECUTABLE}")
endif()

# Robustness in a hostile environment (doc/ROBUSTNESS.md): thread limits, a
# closed standard output, reruns, stale temporaries, FIFOs, Ctrl-C.
add_test(NAME robustness_hostile COMMAND bash ${T}/test_hostile.sh $<TARGET_FILE:double_integrator_cmac>)
set_tests_properties(robustness_hostile PROPERTIES LABELS robustness TIMEOUT 600)
# Checkpoints and agent files under resume: --save-agent resumed, checksums, a replaced --load-agent, CRLF.
add_test(NAME robustness_checkpoints COMMAND bash ${T}/test_checkpoints.sh $<TARGET_FILE:double_integrator_cmac>)
set_tests_properties(robustness_checkpoints PROPERTIES LABELS robustness TIMEOUT 600)

# The sweep (doc/SWEEPS.md). On threads: the base configuration's trials.csv
# reproduced, bad input, interrupted and killed sweeps resumed. Over MPI:
# mpirun -np 1 and -np 2 give the bytes of threads, a killed rank resumed;
# label mpi, which make check-sanitize leaves out (Open MPI's own leaks at
# MPI_Init fail LeakSanitizer).
add_test(NAME suite_smoke COMMAND bash ${T}/test_suite.sh $<TARGET_FILE:suite> $<TARGET_FILE:make_report>)
add_test(NAME sweep_threads COMMAND bash ${T}/test_sweep.sh $<TARGET_FILE:sweep> $<TARGET_FILE:pendulum_cmac>
  ${PROJECT_SOURCE_DIR}/experiments/configs)
set_tests_properties(sweep_threads PROPERTIES LABELS "sweep;robustness" TIMEOUT 300)
get_target_property(rli_sweep_definitions sweep COMPILE_DEFINITIONS)
if(rli_sweep_definitions MATCHES "RLI_HAVE_MPI" AND MPIEXEC_EXECUTABLE)
  add_test(NAME sweep_mpi COMMAND bash ${T}/test_sweep_mpi.sh $<TARGET_FILE:sweep> ${MPIEXEC_EXECUTABLE}
    ${PROJECT_SOURCE_DIR}/experiments/configs)
  set_tests_properties(sweep_mpi PROPERTIES LABELS "sweep;mpi" TIMEOUT 300)
endif()
