rli_add_test(NAME test_simulation SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_simulation.cpp LIBS rlinterface)
rli_add_test(NAME test_environments SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_environments.cpp LIBS environments)
rli_add_test(NAME test_lqr SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_lqr.cpp LIBS agents environments)
