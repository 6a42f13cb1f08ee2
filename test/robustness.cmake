# Robustness (issue 7, doc/ROBUSTNESS.md): bad input, interrupted and resumed
# runs, divergence. Shell scripts that run the built mains. Included by
# test/CMakeLists.txt.
add_test(NAME robustness_bad_input
  COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/test_bad_input.sh $<TARGET_FILE:double_integrator_cmac>)
add_test(NAME robustness_resume
  COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/test_resume.sh $<TARGET_FILE:pendulum_cmac>)
add_test(NAME robustness_divergence
  COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/test_divergence.sh $<TARGET_FILE:double_integrator_cmac>)
set_tests_properties(robustness_bad_input robustness_resume robustness_divergence PROPERTIES
  LABELS robustness TIMEOUT 600)
