#!/usr/bin/env bash
# An absurd learning rate makes the Q estimates overflow: the replications
# stop with a message naming configuration, replication and trial, the main
# exits 1, summary.json counts them and never averages NaN.
# Usage: test_divergence.sh DOUBLE_INTEGRATOR_CMAC
source "$(dirname "$0")/support/shell_test.sh" divergence "$1"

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

# Costs beyond double precision are never reported as results: a trial whose
# cost is infinite stops its replication like a divergence, and statistics
# that overflow fail the run (exit 1); no inf or nan in any file or line.
# no_non_finite FILE...: no inf or nan where a number goes (a CSV field, a
# figure on stdout, a JSON value).
no_non_finite() {
  ! grep -qiE '(^|[ ,(:])-?(inf|nan)([ ,)]|$)' "$@"
}
"$main" --replications 2 --trials 3 --sarsa.learning false --double_integrator.a_min -1e300 \
  --double_integrator.a_max 1e300 -o inf_trial >inf_trial.out 2>inf_trial.err
rc=$?
[[ $rc -eq 1 ]] || fail "infinite trial cost: exit $rc, expected 1"
grep -q "^$name: double_integrator/cmac/uniform, replication 0, trial 1: the trial's cost is inf (beyond double precision)$" inf_trial.err ||
  fail "infinite trial cost: no message naming replication and trial: $(cat inf_trial.err)"
grep -q '"diverged_replications": 2' inf_trial/summary.json || fail "infinite trial cost: not counted as diverged"
no_non_finite inf_trial/trials.csv inf_trial.out && no_non_finite <(grep -v "trial's cost is" inf_trial/summary.json) || fail "infinite trial cost: inf or nan reported"
echo "ok: infinite trial cost: $(grep -m1 'trial 1:' inf_trial.err)"

"$main" --replications 3 --trials 5 --sarsa.learning false --double_integrator.failure_penalty 1e308 \
  -o overflow >overflow.out 2>overflow.err
rc=$?
[[ $rc -eq 1 ]] || fail "overflowing statistics: exit $rc, expected 1"
grep -q "^$name: error: the reported cost.mean, cost.sd, cost.se are not finite (see the messages above and summary.json)$" overflow.err ||
  fail "overflowing statistics: no error line: $(cat overflow.err)"
no_non_finite overflow/trials.csv overflow/summary.json overflow.out || fail "overflowing statistics: inf or nan reported"
echo "ok: overflowing statistics: $(tail -1 overflow.err)"

# One replication: its sd and se are undefined, shown as n/a, not nan.
"$main" --replications 1 --trials 2 -o one >one.out 2>one.err || fail "one replication: exit $?"
no_non_finite one.out || fail "one replication: nan on stdout: $(cat one.out)"
echo "ok: one replication: $(head -1 one.out)"

# lqr: a start too far for double precision fails instead of printing inf.
lqr=$(dirname "$main")/lqr
"$lqr" --p0 1e308 -o lqr.csv >lqr.out 2>lqr.err
rc=$?
[[ $rc -eq 1 && ! -e lqr.csv ]] || fail "lqr --p0 1e308: exit $rc, expected 1 and no trajectory"
grep -q "^lqr: error: the cumulative cost is inf (beyond double precision); accepted: a start state whose cost is finite$" lqr.err ||
  fail "lqr --p0 1e308: $(cat lqr.err)"
no_non_finite lqr.out || fail "lqr --p0 1e308 printed inf: $(cat lqr.out)"
echo "ok: $(cat lqr.err)"

# make_report reads the mains' own output when every replication diverged
# (null means), and refuses a count that is not an integer in range.
make_report=$(dirname "$main")/report/make_report
"$make_report" --results all --no-figures >report.out 2>report.err || fail "make_report over all-diverged results: $(cat report.err)"
[[ -f all/REPORT.md ]] || fail "make_report wrote no REPORT.md"
echo "ok: make_report reads a run whose every replication diverged"
mkdir -p huge && cp all/trials.csv huge/ && sed 's/^  "replications": 3,/  "replications": 1e300,/' all/summary.json >huge/summary.json
grep -q '"replications": 1e300' huge/summary.json || fail "the test's edit of summary.json did not apply"
"$make_report" --results huge --no-figures >report.out 2>report.err
rc=$?
[[ $rc -eq 1 ]] && grep -q '^make_report: huge/summary.json: key "replications" is not an integer in range (1e+300)$' report.err ||
  fail "make_report over replications 1e300: exit $rc: $(cat report.err)"
echo "ok: $(cat report.err)"
