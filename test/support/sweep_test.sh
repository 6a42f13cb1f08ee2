# Sourced by the sweep's shell tests:
#   source "$(dirname "$0")/support/sweep_test.sh" TOPIC SWEEP
# the set-up of support/shell_test.sh with sweep (and main) the sweep
# program, and
#   same_results DIR1 DIR2 WHAT   fail unless sweep.csv and summary.csv are the
#                                 same bytes and summary.json is, wall times
#                                 and date aside
source "$(dirname "${BASH_SOURCE[0]}")/shell_test.sh" "$1" "$2"
sweep=$main
strip() { grep -v -e '"wall_seconds":' -e '"date":' "$1"; }
same_results() {
  cmp "$1/sweep.csv" "$2/sweep.csv" || fail "$3: sweep.csv differs"
  cmp "$1/summary.csv" "$2/summary.csv" || fail "$3: summary.csv differs"
  diff <(strip "$1/summary.json") <(strip "$2/summary.json") >/dev/null || fail "$3: summary.json differs"
}
