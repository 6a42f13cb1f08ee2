#!/usr/bin/env bash
# The installed package as a user sees it: install the build into a fresh
# prefix, then configure, build and run doc/examples as an outside project
# that finds it with find_package(rli CONFIG REQUIRED).
#   check_install.sh BUILD_DIR SOURCE_DIR WORK_DIR CXX [LINK_FLAGS]
set -euo pipefail
build=$1 source=$2 work=$3 cxx=$4 link_flags=${5:-}
rm -rf "$work"
mkdir -p "$work"
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" > "$work/install.log"
for f in include/rlinterface/simulation.h include/rlinterface/testing/conformance.h include/agents/sarsa_agent.h \
         include/environments/pendulum.h include/experiments/lib/experiment_main.h lib/cmake/rli/rliConfig.cmake \
         lib/cmake/rli/rliConfigVersion.cmake; do
  [ -f "$prefix/$f" ] || { echo "check_install: $f was not installed"; exit 1; }
done
# Nothing of the rest of the tree is installed.
if [ -e "$prefix/include/test" ] || [ -e "$prefix/include/doc" ]; then echo "check_install: test/ or doc/ installed"; exit 1; fi
cmake -S "$source/doc/examples" -B "$work/examples" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_CXX_COMPILER="$cxx" \
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_EXE_LINKER_FLAGS="$link_flags" > "$work/configure.log" || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/examples" -j2 > "$work/build.log" || { tail -50 "$work/build.log"; exit 1; }
(cd "$work/examples" && ctest --output-on-failure)
