#!/usr/bin/env bash
# The library as a subproject (add_subdirectory): the parent's build type,
# flags and tests stay its own, and the core configures without Boost at all.
#   check_subproject.sh SOURCE_DIR WORK_DIR CXX
set -euo pipefail
source=$1 work=$2 cxx=$3
rm -rf "$work"
mkdir -p "$work"
here=$(cd "$(dirname "$0")" && pwd)
# CMAKE_DISABLE_FIND_PACKAGE_Boost: any find_package(Boost) of the core would fail the configure.
cmake -S "$here/subproject" -B "$work/build" -DRLI_SOURCE_DIR="$source" -DCMAKE_CXX_COMPILER="$cxx" \
  -DBUILD_TESTING=ON -DCMAKE_DISABLE_FIND_PACKAGE_Boost=ON > "$work/configure.log" || { cat "$work/configure.log"; exit 1; }
build_type=$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$work/build/CMakeCache.txt")
[ -z "$build_type" ] || { echo "check_subproject: the library set the parent's build type to '$build_type'"; exit 1; }
cmake --build "$work/build" -j2 > "$work/build.log" || { tail -50 "$work/build.log"; exit 1; }
# Only the parent's own test is registered.
tests=$(cd "$work/build" && ctest -N | sed -n 's/^Total Tests: //p')
[ "$tests" = 1 ] || { echo "check_subproject: $tests tests registered, expected only the parent's one"; exit 1; }
(cd "$work/build" && ctest --output-on-failure)
