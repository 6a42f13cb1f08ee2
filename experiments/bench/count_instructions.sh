#!/bin/sh
# Instructions per decision step of each configuration of Tables 6 and 7,
# counted by callgrind: unlike wall time, the count does not move with the
# machine's load or a virtual machine's speed, so two runs agree exactly and
# two commits compare fairly (doc/PERFORMANCE.md).
#   count_instructions.sh REPRODUCE [REPLICATIONS] [ONLY]
# REPRODUCE: the reproduce program; REPLICATIONS: per configuration (default 2);
# ONLY: a configuration id filter as reproduce --only takes (default: all).
# Prints "configuration instructions steps instructions/step" (the instructions
# of run_replication; --only also runs the environment's optimum, whose single
# 200-step evaluation adds a few hundred thousand). Needs valgrind.
set -e
reproduce=${1:?usage: count_instructions.sh REPRODUCE [REPLICATIONS] [ONLY]}
replications=${2:-2}
only=${3:-}
command -v valgrind >/dev/null || { echo "count_instructions: valgrind is not installed" >&2; exit 1; }
[ -x "$reproduce" ] || { echo "count_instructions: $reproduce is not an executable" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
ids=""
for e in double_integrator pendulum; do
  for a in cmac instance_based case_based; do
    for k in uniform nonuniform; do ids="$ids $e/$a/$k"; done
  done
done
ids=$(echo $ids | tr ' ' '\n' | grep -F -e "$only")
printf '%-44s %14s %9s %10s\n' configuration instructions steps per_step
for id in $ids; do
  rm -rf "$work/r" "$work"/callgrind.out.*
  valgrind --tool=callgrind --callgrind-out-file="$work/callgrind.out.%p" --toggle-collect='rli::run_replication*' \
    "$reproduce" --only "$id" --replications "$replications" --threads 1 --no-figures --results "$work/r" \
    >/dev/null 2>&1
  ir=$(grep -h '^summary:' "$work"/callgrind.out.* | awk '{s += $2} END {print s}')
  csv="$work/r/$(echo "$id" | tr / _).csv"
  steps=$(grep -v '^#' "$csv" | awk -F, 'NR > 1 {s += $3} END {print s}')
  printf '%-44s %14s %9s %10.0f\n' "$id" "$ir" "$steps" "$(echo "$ir / $steps" | bc -l)"
done
