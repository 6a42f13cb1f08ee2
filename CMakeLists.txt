cmake_minimum_required(VERSION 3.20)
project(rli VERSION 0.2.0 LANGUAGES CXX
  DESCRIPTION "RL-Interface for continuous state and action spaces (Santamaria, Sutton & Ram 1997)")

# Top level: the reproduction's defaults (Release, experiments, tests). As a
# subproject (add_subdirectory, FetchContent) nothing is forced on the parent:
# no build type, no flags, no tests, and only the libraries are built unless
# asked for (RLI_BUILD_EXPERIMENTS, RLI_BUILD_TESTING).
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(RLI_TOP_LEVEL ON)
else()
  set(RLI_TOP_LEVEL OFF)
endif()
if(RLI_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  # Results must not depend on the build: Release (-O3 -DNDEBUG with GCC), no
  # -ffast-math, -march=native only on request (RLI_NATIVE=ON).
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RLI_BUILD_EXPERIMENTS "Build the experiment library, the paper's mains, the report and the benchmarks"
  ${RLI_TOP_LEVEL})
option(RLI_BUILD_TESTING "Build and register the tests (also needs BUILD_TESTING)" ${RLI_TOP_LEVEL})
option(RLI_BUILD_EXAMPLES "Build the examples of doc/examples" ${RLI_TOP_LEVEL})
option(RLI_INSTALL "Generate the install rules and the rli CMake package" ON)
option(RLI_NATIVE "Compile with -march=native (faster; results may differ across machines)" OFF)
option(RLI_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RLI_WERROR "Treat compiler warnings as errors (the project's own targets only)" OFF)
# The libraries' sources compiled in batches of 16: a fresh build (what
# `make run` waits for) takes about half the compile time, since the heavy
# headers (Eigen, Boost.Program_options, nlohmann/json) are parsed once per
# batch. Turn it off for faster incremental rebuilds while editing.
option(RLI_UNITY_BUILD "Compile each library's sources in batches (unity build)" ON)
if(RLI_TOP_LEVEL)
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
  # A static library's sources compile without waiting for the libraries it
  # links (only the programs' links wait): both cores stay busy in a fresh build.
  set(CMAKE_OPTIMIZE_DEPENDENCIES ON)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
if(RLI_BUILD_EXPERIMENTS)
  find_package(Boost 1.71 REQUIRED COMPONENTS program_options)
  find_package(nlohmann_json 3 REQUIRED)
  find_package(Threads REQUIRED)
endif()

# Warnings, -march=native and the sanitizers for the project's own targets,
# linked PRIVATE (through $<BUILD_INTERFACE:...> on libraries) so that none of
# it reaches a parent project or an installed user.
add_library(rli_build_options INTERFACE)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(rli_build_options INTERFACE -Wall -Wextra -Wpedantic $<$<BOOL:${RLI_WERROR}>:-Werror>)
elseif(MSVC)
  target_compile_options(rli_build_options INTERFACE /W4 $<$<BOOL:${RLI_WERROR}>:/WX>)
endif()
if(RLI_NATIVE)
  target_compile_options(rli_build_options INTERFACE -march=native)
endif()
if(RLI_SANITIZE)
  target_compile_options(rli_build_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=all)
  target_link_options(rli_build_options INTERFACE -fsanitize=address,undefined)
endif()

# Headers are included by their repository paths (<agents/cmac.h>). In the
# build tree the include folder holds links to the library folders only, so
# the rest of the tree (test/, doc/, ...) is not on anyone's include path.
set(RLI_INCLUDE_DIR ${PROJECT_BINARY_DIR}/rli_include)
file(MAKE_DIRECTORY ${RLI_INCLUDE_DIR})
foreach(folder rlinterface agents environments experiments)
  if(NOT EXISTS ${RLI_INCLUDE_DIR}/${folder})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${folder} ${RLI_INCLUDE_DIR}/${folder} SYMBOLIC COPY_ON_ERROR)
  endif()
endforeach()

include(GNUInstallDirs)
# rli_library(NAME name EXPORT_NAME x SOURCES ...): a library of the package,
# target rli_<x> with the alias rli::<x>, headers at their repository paths.
function(rli_library)
  cmake_parse_arguments(L "" "NAME;EXPORT_NAME" "SOURCES" ${ARGN})
  add_library(${L_NAME} STATIC ${L_SOURCES})
  add_library(rli::${L_EXPORT_NAME} ALIAS ${L_NAME})
  set_target_properties(${L_NAME} PROPERTIES EXPORT_NAME ${L_EXPORT_NAME})
  target_compile_features(${L_NAME} PUBLIC cxx_std_20)
  target_include_directories(${L_NAME} PUBLIC $<BUILD_INTERFACE:${RLI_INCLUDE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${L_NAME} PRIVATE $<BUILD_INTERFACE:rli_build_options>)
  if(RLI_UNITY_BUILD)
    set_target_properties(${L_NAME} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 16)
  endif()
  set_property(GLOBAL APPEND PROPERTY RLI_PACKAGE_TARGETS ${L_NAME})
endfunction()

if(RLI_BUILD_TESTING)
  include(CTest)
endif()

add_subdirectory(rlinterface)
add_subdirectory(rlinterface/testing)
add_subdirectory(environments)
add_subdirectory(agents)
if(RLI_BUILD_EXPERIMENTS)
  add_subdirectory(experiments)
endif()
if(RLI_BUILD_EXAMPLES)
  add_subdirectory(doc/examples)
endif()
# `make run` needs no test library: without Boost.Test the tests are left out,
# with a note; RLI_REQUIRE_TESTS (set by `make check`) makes that an error.
option(RLI_REQUIRE_TESTS "Fail at configure time when the tests cannot be built" OFF)
if(RLI_BUILD_TESTING AND BUILD_TESTING)
  if(RLI_REQUIRE_TESTS)
    find_package(Boost 1.71 REQUIRED COMPONENTS unit_test_framework)
  else()
    find_package(Boost 1.71 QUIET COMPONENTS unit_test_framework)
  endif()
  if(TARGET Boost::unit_test_framework)
    add_subdirectory(test)
  else()
    message(STATUS "rli: Boost.Test (libboost-test-dev) not found: the tests are not built; `make check` installs it")
  endif()
endif()

# The installed package: cmake --install build --prefix P gives
# P/include/<folder>/<header>.h, P/lib/librli_*.a and P/lib/cmake/rli/ with
# rliConfig.cmake, its version file and the exported targets rli::rlinterface,
# rli::environments, rli::agents, rli::testing (and rli::report,
# rli::experiments, rli::sweep when RLI_BUILD_EXPERIMENTS is on).
if(RLI_INSTALL)
  include(CMakePackageConfigHelpers)
  get_property(rli_targets GLOBAL PROPERTY RLI_PACKAGE_TARGETS)
  foreach(t IN LISTS rli_targets)
    get_target_property(sources ${t} SOURCES)
    get_target_property(dir ${t} SOURCE_DIR)
    file(RELATIVE_PATH folder ${PROJECT_SOURCE_DIR} ${dir})
    foreach(s IN LISTS sources)
      if(s MATCHES "\\.h$")
        cmake_path(ABSOLUTE_PATH s BASE_DIRECTORY ${dir} OUTPUT_VARIABLE header)
        cmake_path(RELATIVE_PATH header BASE_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE relative)
        cmake_path(GET relative PARENT_PATH destination)
        install(FILES ${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/${destination})
      endif()
    endforeach()
  endforeach()
  install(TARGETS ${rli_targets} EXPORT rliTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  set(RLI_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/rli)
  install(EXPORT rliTargets NAMESPACE rli:: DESTINATION ${RLI_CMAKE_DIR})
  if(RLI_BUILD_EXPERIMENTS)
    install(DIRECTORY experiments/configs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/rli/configs FILES_MATCHING PATTERN "*.ini")
  endif()
  file(CONFIGURE OUTPUT ${PROJECT_BINARY_DIR}/rliConfig.cmake @ONLY CONTENT [=[
# rli @PROJECT_VERSION@: find_package(rli CONFIG REQUIRED), then link
# rli::rlinterface, rli::environments, rli::agents, rli::testing
# (and rli::report, rli::experiments, rli::sweep when they were built).
include(CMakeFindDependencyMacro)
find_dependency(Eigen3 3.3 NO_MODULE)
set(rli_HAS_EXPERIMENTS @RLI_BUILD_EXPERIMENTS@)
if(rli_HAS_EXPERIMENTS)
  find_dependency(Boost 1.71 COMPONENTS program_options)
  find_dependency(nlohmann_json 3)
  find_dependency(Threads)
endif()
include(${CMAKE_CURRENT_LIST_DIR}/rliTargets.cmake)
]=])
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/rliConfigVersion.cmake COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/rliConfig.cmake ${PROJECT_BINARY_DIR}/rliConfigVersion.cmake
    DESTINATION ${RLI_CMAKE_DIR})
endif()
