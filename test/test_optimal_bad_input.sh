#!/usr/bin/env bash
# The optimal main (doc/OPTIMAL.md) on bad input: one line on stderr naming
# the option and what is accepted, exit status 2, nothing written; --help
# exits 0 and names every option; a small run writes its trajectory.
# Usage: test_optimal_bad_input.sh OPTIMAL
set -u
main=$1
work=$(mktemp -d "${TMPDIR:-/tmp}/rli_optimal.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
failures=0

# expect REGEX ARGS...: exit status 2, one line matching "optimal: error: REGEX", no file written.
expect() {
  local pattern=$1
  shift
  timeout 20 "$main" -o out/t.csv "$@" >stdout.txt 2>stderr.txt
  local rc=$? line
  line=$(cat stderr.txt)
  if [[ $rc -ne 2 || $(wc -l <stderr.txt) -ne 1 || ! $line =~ ^optimal:\ error:\ $pattern || -e out/t.csv ]]; then
    echo "FAIL [$*]: exit $rc, message '$line' (expected status 2 and '$pattern')"
    failures=$((failures + 1))
  else
    echo "ok   [$*]: $line"
  fi
  rm -rf out
}

expect "--grid: '2' is not accepted; accepted: N or N0xN1 with 3 to 100000" --grid 2
expect "--grid: '10x' is not accepted" --grid 10x
expect "--grid: '' is not accepted" --grid 33,,65
expect "--action-levels = -1 is out of range; accepted: \[0, 100000\]" --action-levels -1
expect "--action-placement = middle is not accepted; accepted: midpoints, endpoints" --action-placement middle
expect "--max-steps = 100001 is out of range" --max-steps 100001
expect "--threads = 0 is out of range; accepted: \[1, 64\]" --threads 0
expect "--tolerance = 2 is out of range; accepted: \[0, 1\]" --tolerance 2
expect "--environment = mountain_car is not accepted; accepted: double_integrator, pendulum" --environment mountain_car
expect "cannot read config file 'missing.ini'" --config missing.ini
expect "unrecognised option '--bogus'" --bogus 1
expect "argument 'extra' is not accepted" extra

"$main" --help >help.txt 2>&1 || { echo "FAIL: --help exit status $?"; failures=$((failures + 1)); }
for option in --environment --config --grid --action-levels --action-placement --max-steps --threads --tolerance --output; do
  grep -q -- "$option" help.txt || { echo "FAIL: --help does not name $option"; failures=$((failures + 1)); }
done

if timeout 60 "$main" --environment double_integrator --grid 33 -o run/t.csv >run.txt 2>&1 &&
   [[ $(head -1 run/t.csv) == "time,p,v,a,cumulative_cost" && $(wc -l <run/t.csv) -eq 202 ]] &&
   grep -q "optimum (simulated greedy policy): 1.4298" run.txt; then
  echo "ok   a 33 x 33 run writes 201 rows and its optimum"
else
  echo "FAIL: the 33 x 33 run"; cat run.txt; failures=$((failures + 1))
fi
[[ $failures -eq 0 ]] || { echo "$failures failure(s)"; exit 1; }
