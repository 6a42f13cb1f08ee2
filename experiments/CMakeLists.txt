# The experiment layer: shared runner/config/output code, then one main per experiment.
set(RLI_CONFIG_DIR ${CMAKE_CURRENT_SOURCE_DIR}/configs)

add_library(experiments_lib STATIC
  lib/cli.cpp lib/cli.h
  lib/output_file.cpp lib/output_file.h)
target_include_directories(experiments_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(experiments_lib PUBLIC agents environments rlinterface Boost::program_options
  nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(experiments_lib PUBLIC RLI_CONFIG_DIR="${RLI_CONFIG_DIR}")

add_executable(lqr lqr.cpp)
target_link_libraries(lqr PRIVATE experiments_lib)
