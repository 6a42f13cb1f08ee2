# The fuzz targets (test/fuzz/run.sh): the project built with clang's
# coverage instrumentation and ASan + UBSan, plus one executable per target.
#   cmake -S test/fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++-14
cmake_minimum_required(VERSION 3.20)
project(rli_fuzz LANGUAGES CXX)
set(BUILD_TESTING OFF)
set(RLI_BUILD_EXPERIMENTS ON CACHE BOOL "the fuzz targets need the experiment library" FORCE)
set(CMAKE_CXX_FLAGS "${CMAKE_CXX_FLAGS} -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer")
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../.. rli EXCLUDE_FROM_ALL)

add_executable(fuzz_config fuzz_config.cpp)
target_link_libraries(fuzz_config PRIVATE rli::experiments rli_build_options)
target_link_options(fuzz_config PRIVATE -fsanitize=fuzzer,address,undefined)

add_executable(fuzz_agent_file fuzz_agent_file.cpp)
target_link_libraries(fuzz_agent_file PRIVATE rli::experiments rli_build_options)
target_link_options(fuzz_agent_file PRIVATE -fsanitize=fuzzer,address,undefined)

add_executable(fuzz_checkpoint fuzz_checkpoint.cpp)
target_link_libraries(fuzz_checkpoint PRIVATE rli::experiments rli_build_options)
target_link_options(fuzz_checkpoint PRIVATE -fsanitize=fuzzer,address,undefined)

add_executable(fuzz_command_line fuzz_command_line.cpp)
target_link_libraries(fuzz_command_line PRIVATE rli::experiments rli_build_options)
target_link_options(fuzz_command_line PRIVATE -fsanitize=fuzzer,address,undefined)
