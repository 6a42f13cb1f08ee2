# The public conformance suite (rli::testing): check_environment and
# check_agent for any Environment or Agent, with no test framework required.
rli_library(NAME rli_testing EXPORT_NAME testing SOURCES conformance.cpp conformance.h)
target_link_libraries(rli_testing PUBLIC rli::rlinterface)
