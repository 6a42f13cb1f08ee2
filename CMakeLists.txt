cmake_minimum_required(VERSION 3.20)
project(rlinterface_continuous VERSION 0.1.0 LANGUAGES CXX)

# Results must not depend on the build: Release with -O3 by default, no
# -ffast-math, and -march=native only on request (RLI_NATIVE=ON).
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
option(RLI_NATIVE "Compile with -march=native (faster; results may differ across machines)" OFF)
option(RLI_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.71 REQUIRED COMPONENTS program_options unit_test_framework)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

# Common settings every target of the project links against.
add_library(rli_options INTERFACE)
target_compile_features(rli_options INTERFACE cxx_std_20)
target_compile_options(rli_options INTERFACE -Wall -Wextra -Wpedantic)
if(RLI_NATIVE)
  target_compile_options(rli_options INTERFACE -march=native)
endif()
if(RLI_SANITIZE)
  target_compile_options(rli_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(rli_options INTERFACE -fsanitize=address,undefined)
endif()

include(CTest)

add_subdirectory(rlinterface)
add_subdirectory(environments)
add_subdirectory(agents)
add_subdirectory(experiments)
add_subdirectory(doc/examples)

if(BUILD_TESTING)
  add_subdirectory(test)
endif()
