#!/usr/bin/env bash
# An interrupted run keeps its finished replications and --resume completes it
# with the same trials.csv (byte for byte) and summary.json (but for the wall
# time, the date and the output folder) as an uninterrupted run.
# Usage: test_resume.sh PENDULUM_CMAC
source "$(dirname "$0")/support/shell_test.sh" resume "$1"
args=(--replications 60 --threads 1)

# wait_for_files DIR N PID: until DIR holds N replication files or PID ends.
wait_for_files() {
  for _ in $(seq 1 2000); do
    local n
    n=$(find "$1" -name 'r*.csv' 2>/dev/null | wc -l)
    [[ $n -ge $2 ]] && return 0
    kill -0 "$3" 2>/dev/null || return 1
    sleep 0.05
  done
  return 1
}

# 1. Start, interrupt with SIGINT after a few replications finished.
"$main" "${args[@]}" -o A >a.out 2>a.err &
pid=$!
wait_for_files A/replications 3 "$pid" || fail "no replication finished before the run ended"
kill -INT "$pid"
wait "$pid"
rc=$?
[[ $rc -eq 130 ]] || fail "interrupted run: exit status $rc, expected 130; stderr: $(tr '\r' '\n' <a.err | tail -3)"
kept=$(find A/replications -name 'r*.csv' | wc -l)
[[ $kept -ge 3 && $kept -lt 60 ]] || fail "interrupted run kept $kept replication files"
[[ ! -e A/trials.csv && ! -e A/summary.json ]] || fail "interrupted run wrote trials.csv or summary.json"
[[ -z $(find A -name '*.tmp.*') ]] || fail "temporary files left: $(find A -name '*.tmp.*')"
grep -q "^$name: interrupted: [0-9]* of 60 replications finished, kept in A/replications; no trials.csv or summary.json written$" a.err ||
  fail "no 'interrupted' line: $(tr '\r' '\n' <a.err | tail -3)"
resume=$(sed -n "s/^$name: to resume: //p" a.err)
[[ $resume == *" --replications 60 --threads 1 -o A --resume" ]] || fail "resume hint '$resume'"
echo "ok: interrupted with exit 130, $kept replications kept; hint: $resume"

# 2. Resuming with another configuration is refused, and keeps the files.
"$main" "${args[@]}" -o A --sarsa.alpha 0.2 --resume >m.out 2>m.err
rc=$?
[[ $rc -eq 2 ]] || fail "mismatched resume: exit $rc, expected 2"
grep -q "^$name: error: --resume: 'A/replications/r[0-9]*.csv' was written by another configuration (sarsa.alpha = 0.10000000000000001 there, 0.20000000000000001 here); resume with the options of the interrupted run, or run without --resume to start over (see --help)$" m.err ||
  fail "mismatched resume message: $(cat m.err)"
[[ $(find A/replications -name 'r*.csv' | wc -l) -eq $kept ]] || fail "mismatched resume changed the kept files"
echo "ok: $(tail -1 m.err)"

# 3. Resume (interrupting it once more with SIGTERM if it is still running), then finish.
$resume >b.out 2>b.err &
pid=$!
wait_for_files A/replications $((kept + 3)) "$pid" && kill -TERM "$pid"
wait "$pid"
rc=$?
if [[ $rc -eq 130 ]]; then
  grep -q "^$name: resuming: $kept of 60 replications already finished in A/replications$" b.err ||
    fail "no 'resuming' line: $(tr '\r' '\n' <b.err | tail -3)"
  echo "ok: the resumed run was interrupted again (SIGTERM) with $(find A/replications -name 'r*.csv' | wc -l) replications"
  $resume >b.out 2>b.err
  rc=$?
fi
[[ $rc -eq 0 ]] || fail "resumed run: exit $rc; $(tr '\r' '\n' <b.err | tail -3)"
[[ -f A/trials.csv && -f A/summary.json ]] || fail "resumed run wrote no results"
[[ ! -e A/replications ]] || fail "the replication files were not removed after the complete run"

# 4. The same as an uninterrupted run.
"$main" "${args[@]}" -o B >c.out 2>c.err || fail "uninterrupted run failed: $(cat c.err)"
cmp A/trials.csv B/trials.csv || fail "trials.csv differs from the uninterrupted run's"
strip() { grep -v -e '"wall_seconds":' -e '"date":' -e '"output":' "$1"; }
diff <(strip A/summary.json) <(strip B/summary.json) || fail "summary.json differs from the uninterrupted run's"
echo "ok: trials.csv identical ($(wc -l <A/trials.csv) lines), summary.json identical but for wall_seconds, date, output"
