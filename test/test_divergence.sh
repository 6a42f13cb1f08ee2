#!/usr/bin/env bash
# An absurd learning rate makes the Q estimates overflow: the replications
# stop with a message naming configuration, replication and trial, the main
# exits 1, summary.json counts them and never averages NaN.
# Usage: test_divergence.sh DOUBLE_INTEGRATOR_CMAC
set -u
main=$1
name=$(basename "$main")
work=$(mktemp -d "${TMPDIR:-/tmp}/rli_divergence.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
fail() {
  echo "FAIL: $*"
  exit 1
}

# Every replication diverges.
"$main" --replications 3 --trials 50 --sarsa.alpha 1e6 -o all >all.out 2>all.err
rc=$?
[[ $rc -eq 1 ]] || fail "exit status $rc, expected 1"
n=$(grep -c "^$name: double_integrator/cmac/uniform, replication [0-2], trial [0-9]*: diverged: a Q estimate or TD error became \(inf\|-inf\|nan\|-nan\)$" all.err)
[[ $n -eq 3 ]] || fail "$n divergence messages, expected 3: $(cat all.err)"
grep -q "^$name: error: 3 of 3 replications diverged (see the messages above and summary.json)$" all.err ||
  fail "no final error line: $(tail -1 all.err)"
grep -q '"diverged_replications": 3' all/summary.json || fail "summary.json does not count 3 diverged replications"
grep -q '"mean": null' all/summary.json || fail "summary.json has a mean over no replications"
grep -qi 'nan' all/summary.json && fail "summary.json holds NaN"
grep -q "no replication reached the reported trial" all.out || fail "stdout: $(cat all.out)"
echo "ok: all diverged: $(grep -m1 'diverged:' all.err)"

# Some replications diverge (short run): the others are summarised.
"$main" --replications 3 --trials 5 --sarsa.alpha 1e6 -o some >some.out 2>some.err
rc=$?
[[ $rc -eq 1 ]] || fail "exit status $rc, expected 1"
d=$(sed -n 's/.*"diverged_replications": \([0-9]*\).*/\1/p' some/summary.json)
[[ $d -ge 1 && $d -le 2 ]] || fail "diverged_replications = $d, expected 1 or 2 (the test's premise)"
grep -q "\"n\": $((3 - d))" some/summary.json || fail "the cost is not summarised over the $((3 - d)) finished replications"
grep -qi 'nan' some/summary.json && fail "summary.json holds NaN"
grep -q "; $d replications DIVERGED$" some.out || fail "stdout does not mark the divergence: $(cat some.out)"
echo "ok: $d of 3 diverged, the rest summarised: $(head -1 some.out)"
