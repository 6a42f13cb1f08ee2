# A user's project that adds the library with add_subdirectory.
cmake_minimum_required(VERSION 3.20)
project(rli_subproject_user LANGUAGES CXX)
enable_testing()
add_subdirectory(${RLI_SOURCE_DIR} rli)

add_executable(user_app user_app.cpp)
target_link_libraries(user_app PRIVATE rli::agents rli::environments)
add_test(NAME user_app COMMAND user_app)

# Nothing of the library's own build settings reaches the user's targets.
foreach(t rli::rlinterface rli::agents rli::environments)
  get_target_property(options ${t} INTERFACE_COMPILE_OPTIONS)
  if(options)
    message(FATAL_ERROR "${t} passes compile options to its users: ${options}")
  endif()
endforeach()
if(TARGET rli::experiments OR TARGET reproduce)
  message(FATAL_ERROR "the experiments were built although this is not the top-level project")
endif()
