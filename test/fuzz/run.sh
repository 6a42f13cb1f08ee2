#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (-fsanitize=fuzzer,address,undefined)
# into build-fuzz/ and runs each for FUZZ_SECONDS (default 60) from its
# committed seed corpus (test/fuzz/corpus/<target>/). Exits non-zero when a
# target crashes, leaks, trips a sanitizer or throws an undocumented
# exception; the input that did it is left in build-fuzz/artifacts/.
#   FUZZ_SECONDS=60 FUZZ_SEED=1 JOBS=1 test/fuzz/run.sh [target ...]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${FUZZ_BUILD:-$root/build-fuzz}
seconds=${FUZZ_SECONDS:-60}
# A fixed seed makes a CI run repeatable: the same mutations in the same order
# (FUZZ_SEED=0 lets libFuzzer pick one).
seed=${FUZZ_SEED:-1}
jobs=${JOBS:-1}
cxx=${FUZZ_CXX:-$(command -v clang++-14 || command -v clang++ || true)}
if [[ -z $cxx ]]; then
  echo "test/fuzz/run.sh: clang++ not found; install clang-14 and libclang-rt-14-dev (apt-get install clang-14 libclang-rt-14-dev)" >&2
  exit 1
fi
targets=("$@")
[[ ${#targets[@]} -gt 0 ]] || targets=(fuzz_config fuzz_agent_file fuzz_checkpoint fuzz_command_line)

# Configured every time (cheap), so a target added since the last run is known.
if [[ ! -f $build/CMakeCache.txt ]]; then
  cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER="$cxx" >/dev/null
else
  cmake -S "$here" -B "$build" >/dev/null
fi
cmake --build "$build" -j"$jobs" --target "${targets[@]}"

status=0
for target in "${targets[@]}"; do
  corpus=$here/corpus/${target#fuzz_}
  work=$build/corpus/${target#fuzz_}
  artifacts=$build/artifacts/$target/
  mkdir -p "$work" "$artifacts"
  dict=()
  [[ -f $here/${target#fuzz_}.dict ]] && dict=(-dict="$here/${target#fuzz_}.dict")
  echo "== $target: ${seconds} s from $(find "$corpus" -type f | wc -l) seed inputs"
  start=$(date +%s)
  if ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    "$build/$target" -seed="$seed" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=4096 \
    -print_final_stats=1 -artifact_prefix="$artifacts" "${dict[@]}" "$work" "$corpus" >"$build/$target.log" 2>&1; then
    echo "== $target: no crash in $(($(date +%s) - start)) s; $(grep -m1 -o 'stat::number_of_executed_units: *[0-9]*' "$build/$target.log" || true)"
  else
    status=1
    echo "== $target: FAILED (log: $build/$target.log, input in $artifacts)"
    tail -40 "$build/$target.log"
  fi
done
exit $status
