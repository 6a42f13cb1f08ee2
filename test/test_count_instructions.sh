#!/bin/sh
# experiments/bench/count_instructions.sh on one configuration and one
# replication: a row with a positive instruction count and the CSV's step
# count, and the same count twice (callgrind's figure does not move with the
# machine's speed); bad input refused. Skipped (77) without valgrind.
#   test_count_instructions.sh SCRIPT REPRODUCE
set -eu
script=$1
reproduce=$2
command -v valgrind >/dev/null || { echo "valgrind not installed: skipped"; exit 77; }
fail() { echo "FAIL: $*" >&2; exit 1; }
first=$(sh "$script" "$reproduce" 1 double_integrator/cmac/uniform)
second=$(sh "$script" "$reproduce" 1 double_integrator/cmac/uniform)
echo "$first"
row=$(echo "$first" | grep '^double_integrator/cmac/uniform ') || fail "no row for the configuration"
echo "$row" | awk '{exit !($2 > 1000000 && $3 > 100 && $4 > 100 && $4 < 100000)}' || fail "implausible row: $row"
[ "$first" = "$second" ] || fail "two counts differ: $first / $second"
if sh "$script" /nonexistent 1 2>/dev/null; then fail "a missing program was accepted"; fi
echo "ok"
