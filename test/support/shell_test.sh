# Sourced by the shell tests of the experiment mains:
#   source "$(dirname "$0")/support/shell_test.sh" TOPIC MAIN
# sets main (the program under test) and name (its basename), runs the test
# in a fresh temporary folder removed at exit, and gives it
#   ok TEXT / bad TEXT   record a check (bad counts a failure and goes on)
#   fail TEXT            a failure that ends the test at once
#   finish               exit 1 if any check failed, else report success
set -u
topic=$1
main=$2
name=$(basename "$main")
work=$(mktemp -d "${TMPDIR:-/tmp}/rli_${topic// /_}.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
failures=0
ok() { echo "ok   $*"; }
bad() {
  echo "FAIL $*"
  failures=$((failures + 1))
}
fail() {
  echo "FAIL: $*"
  exit 1
}
finish() {
  if [[ $failures -gt 0 ]]; then
    echo "$failures $topic checks failed"
    exit 1
  fi
  echo "all $topic checks passed"
}
