#!/bin/sh
# Installs the Debian packages the build needs, when they are missing.
#   install-deps.sh run   what `make run` needs: the compiler, CMake, the
#                         libraries of the experiments, gnuplot for the figures
#   install-deps.sh       everything `make check` needs besides: Boost.Test,
#                         Open MPI (the sweep over ranks), clang-14 and its
#                         sanitizer runtime (the fuzz targets), Doxygen
# As root it runs apt-get; otherwise it prints the exact command to run.
set -e
PACKAGES="cmake g++ make libeigen3-dev libboost-program-options-dev libboost-math-dev nlohmann-json3-dev gnuplot-nox"
if [ "${1:-all}" != run ]; then
  PACKAGES="$PACKAGES libboost-test-dev openmpi-bin libopenmpi-dev clang-14 libclang-rt-14-dev doxygen"
fi
missing=""
for p in $PACKAGES; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
[ -z "$missing" ] && exit 0
echo "install-deps: missing Debian packages:$missing"
if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends $missing
else
  echo "install-deps: run:  sudo apt-get update && sudo apt-get install -y$missing" >&2
  exit 1
fi
