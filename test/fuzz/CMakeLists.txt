# The fuzz targets (test/fuzz/run.sh): the project built with clang's
# coverage instrumentation and ASan + UBSan, plus one executable per target.
#   cmake -S test/fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++-14
cmake_minimum_required(VERSION 3.20)
project(rli_fuzz LANGUAGES CXX)
set(BUILD_TESTING OFF)
set(RLI_BUILD_EXPERIMENTS ON CACHE BOOL "the fuzz targets need the experiment library" FORCE)
set(CMAKE_CXX_FLAGS "${CMAKE_CXX_FLAGS} -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer")
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../.. rli EXCLUDE_FROM_ALL)

# One executable per target: test/fuzz/<target>.cpp.
foreach(target fuzz_config fuzz_agent_file fuzz_checkpoint fuzz_command_line)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE rli::experiments rli_build_options)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
