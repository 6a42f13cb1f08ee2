#!/bin/sh
# Installs the Debian packages the build needs, when they are missing.
# As root it runs apt-get; otherwise it prints the exact command to run.
set -e
PACKAGES="cmake g++ make libeigen3-dev libboost-program-options-dev libboost-test-dev libboost-math-dev nlohmann-json3-dev gnuplot-nox libbenchmark-dev clang-14 libclang-rt-14-dev doxygen openmpi-bin libopenmpi-dev"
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
