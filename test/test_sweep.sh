#!/usr/bin/env bash
# The sweep on threads: a grid point equal to the base configuration gives
# that configuration's trials.csv; the thread count changes no byte; bad
# input is one line with exit status 2 and leaves nothing behind; an
# interrupted (SIGINT) or killed (SIGKILL, a torn journal line) sweep resumes
# to the same sweep.csv and summary.json as an uninterrupted one.
# Usage: test_sweep.sh SWEEP PENDULUM_CMAC CONFIG_DIR
source "$(dirname "$0")/support/sweep_test.sh" sweep "$1"
main=$2
configs=$3
base=(--config "$configs/pendulum_cmac.ini" --skewing nonuniform)
grid=(--grid sarsa.alpha=0.05,0.1,0.2 --grid sarsa.lambda=0.5,0.9)

# 1. The grid point equal to the base configuration is the main's run, byte for byte.
"$sweep" "${base[@]}" --trials 12 "${grid[@]}" --replications 3 --threads 2 --results T2 >t2.out 2>t2.err ||
  fail "sweep failed: $(tail -2 t2.err)"
for f in sweep.csv summary.csv summary.json sweep_cost.png sweep_cost.svg jobs.journal; do
  [[ -s T2/$f ]] || fail "no T2/$f"
done
"$main" "${base[@]}" --trials 12 --replications 3 -o P >/dev/null 2>&1 || fail "pendulum_cmac failed"
# alpha = 0.1, lambda = 0.5 is configuration 2 (the first axis varies slowest)
diff <(grep -v '^#' P/trials.csv | tail -n +2) <(awk -F, '$1 == 2' T2/sweep.csv | cut -d, -f4-) >/dev/null ||
  fail "configuration 2 (the base configuration) differs from pendulum_cmac's trials.csv"
[[ $(grep -v '^#' T2/sweep.csv | head -1) == configuration,sarsa.alpha,sarsa.lambda,replication,trial,steps,cost,cases,in_bounds ]] ||
  fail "sweep.csv header: $(grep -v '^#' T2/sweep.csv | head -1)"
[[ $(grep -v '^#' T2/sweep.csv | tail -n +2 | wc -l) -eq $((6 * 3 * 12)) ]] || fail "sweep.csv rows"
grep -q '"parameters": {' T2/summary.json || fail "no parameters in summary.json"
[[ $(head -1 T2/summary.csv) == configuration,sarsa.alpha,sarsa.lambda,replications,report_trial,cost_mean,cost_sd,cost_se,steps_mean,steps_sd,steps_se,first_all_in_bounds_trial,diverged_replications ]] ||
  fail "summary.csv header: $(head -1 T2/summary.csv)"
[[ $(wc -l <T2/summary.csv) -eq 7 ]] || fail "summary.csv rows"
echo "ok: the base configuration's rows are pendulum_cmac's trials.csv"

# 2. One thread gives the same bytes.
"$sweep" "${base[@]}" --trials 12 "${grid[@]}" --replications 3 --threads 1 --results T1 >/dev/null 2>&1 || fail "sweep --threads 1"
same_results T1 T2 "--threads 1 vs 2"
echo "ok: --threads 1 and 2 give the same sweep.csv and summary.json"

# 3. Bad input: one line naming the option, exit 2, nothing written.
check_bad() {  # EXPECTED_TEXT ARGS...
  local expected=$1
  shift
  "$sweep" "$@" --results BAD >bad.out 2>bad.err
  local rc=$?
  [[ $rc -eq 2 ]] || fail "'$*': exit $rc, expected 2"
  [[ $(wc -l <bad.err) -eq 1 ]] || fail "'$*': not one line: $(cat bad.err)"
  grep -q "^sweep: error: .*$expected" bad.err || fail "'$*': $(cat bad.err)"
  [[ ! -e BAD ]] || fail "'$*' created the results folder"
  echo "ok: $(cat bad.err)"
}
check_bad "--grid: none given" "${base[@]}"
check_bad "'bogus' is not an option of a configuration" --grid bogus=1,2
check_bad "threads cannot be swept" --grid threads=1,2
check_bad "sarsa.alpha is swept twice" --grid sarsa.alpha=0.1 --grid sarsa.alpha=0.2
check_bad "sarsa.alpha is also given as --sarsa.alpha" --sarsa.alpha 0.1 --grid sarsa.alpha=0.2,0.3
check_bad "the value '0.1' appears twice" --grid sarsa.alpha=0.1,0.2,0.1
check_bad "configuration 1 (sarsa.alpha=-1): sarsa.alpha = " --grid sarsa.alpha=0.1,-1
check_bad "configuration 0 (skewing=sometimes): skewing = sometimes is not accepted" --grid skewing=sometimes
check_bad "unrecognised option '--save-agent'" --grid sarsa.alpha=0.1 --save-agent x
"$sweep" --help >help.out 2>&1 || fail "--help failed"
grep -q -- "--grid" help.out && grep -q -- "--sarsa.alpha" help.out && grep -q -- "--resume" help.out ||
  fail "--help does not list --grid, --resume and the configuration options"

# 4. Interrupted with SIGINT after a few jobs: exit 130, the journal kept, --resume completes it.
common=("${base[@]}" "${grid[@]}" --replications 6 --threads 2 --no-figures)
args=("${common[@]}" --trials 60)
wait_for_jobs() {  # DIR N PID: until the journal of DIR holds N jobs or PID ends
  for _ in $(seq 1 600); do
    [[ $(grep -c '^job ' "$1/jobs.journal" 2>/dev/null) -ge $2 ]] && return 0
    kill -0 "$3" 2>/dev/null || return 1
    sleep 0.02
  done
  return 1
}
"$sweep" "${args[@]}" --results U >/dev/null 2>&1 || fail "uninterrupted sweep failed"
"$sweep" "${args[@]}" --results A >a.out 2>a.err &
pid=$!
wait_for_jobs A 3 $pid || fail "no job finished before the sweep ended"
kill -INT $pid
wait $pid
rc=$?
[[ $rc -eq 130 ]] || fail "interrupted sweep: exit $rc, expected 130: $(tail -2 a.err)"
[[ ! -e A/summary.json && ! -e A/sweep.csv ]] || fail "the interrupted sweep wrote results"
kept=$(grep -c '^job ' A/jobs.journal)
grep -q "^sweep: interrupted: $kept of 36 jobs finished, kept in A/jobs.journal" a.err || fail "no 'interrupted' line: $(tail -3 a.err)"
resume=$(sed -n 's/^sweep: to resume (with any number of processes): //p' a.err)
[[ $resume == *" --results A --resume" ]] || fail "resume hint '$resume'"
$resume >b.out 2>b.err || fail "resumed sweep failed: $(tail -2 b.err)"
grep -q "^sweep: resuming: $kept of 36 jobs already finished in A/jobs.journal" b.err || fail "no 'resuming' line: $(cat b.err)"
same_results A U "interrupted and resumed"
echo "ok: interrupted after $kept jobs (exit 130), resumed to the same bytes"

# 5. Killed (SIGKILL) and a torn last line: the torn line is ignored, the rest reused.
"$sweep" "${args[@]}" --results K >/dev/null 2>&1 &
pid=$!
wait_for_jobs K 4 $pid || fail "no job finished before the sweep ended"
{
  kill -KILL $pid
  wait $pid
} 2>/dev/null  # no "Killed" notice
printf 'job 5 3 0123' >>K/jobs.journal
"$sweep" "${args[@]}" --results K --resume >k.out 2>k.err || fail "resume after SIGKILL failed: $(tail -2 k.err)"
grep -q "^sweep: resuming: .* (1 damaged lines ignored)$" k.err || fail "the torn line was not reported: $(cat k.err)"
same_results K U "killed and resumed"
echo "ok: killed with SIGKILL, a torn line ignored, resumed to the same bytes"

# 6. Resuming another sweep's journal is refused and keeps it.
cp K/jobs.journal j.saved
"$sweep" "${common[@]}" --trials 61 --results K --resume >m.out 2>m.err
rc=$?
[[ $rc -eq 2 ]] || fail "resume of another sweep: exit $rc, expected 2: $(cat m.err)"
grep -q "holds configuration 0 of another sweep" m.err || fail "mismatch message: $(cat m.err)"
cmp -s j.saved K/jobs.journal || fail "a refused resume changed the journal"
echo "ok: $(cat m.err)"
