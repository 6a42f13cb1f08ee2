# Statistics, reporting and plotting for the paper reproduction (no RL code).
add_library(rli_report STATIC
  claims.cpp
  figures.cpp
  format.cpp
  learning_curves.cpp
  paper_values.cpp
  report.cpp
  results.cpp
  statistics.cpp
)
# #include "report/statistics.h" from the experiments/ folder.
target_include_directories(rli_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(rli_report
  PUBLIC rli_options
  PRIVATE nlohmann_json::nlohmann_json Boost::boost
)

add_executable(make_report ${CMAKE_CURRENT_SOURCE_DIR}/../make_report.cpp)
target_link_libraries(make_report PRIVATE rli_report rli_options)
