#!/usr/bin/env bash
# A hostile environment around an experiment main: too little memory for the
# worker threads, a closed standard output, a rerun into a folder of an
# earlier run, stale temporaries of a killed run, Ctrl-C during a long trial.
# Usage: test_hostile.sh DOUBLE_INTEGRATOR_CMAC
source "$(dirname "$0")/support/shell_test.sh" hostile-environment "$1"
short=(--replications 4 --trials 3)

# A dead process id: stale temporaries carry one.
sleep 0 &
dead=$!
wait "$dead"

# Worker threads that cannot be created: the run goes on with the threads it
# has (results do not depend on the count), no abort. 8 MiB of stack per
# thread do not fit under this address-space limit.
(ulimit -v 400000 && exec "$main" --replications 200 --trials 3 --threads 200 -o t200 >t200.out 2>t200.err)
rc=$?
"$main" --replications 200 --trials 3 --threads 1 -o t200ref >/dev/null 2>&1
if grep -q AddressSanitizer t200.err; then
  ok "[threads under ulimit -v] skipped: the sanitizer runtime needs more address space"
elif [[ $rc -eq 0 ]] && cmp -s t200/trials.csv t200ref/trials.csv &&
  grep -q "^$name: note: started [0-9]* of 200 worker threads" t200.err; then
  ok "[threads under ulimit -v] exit 0, same trials.csv: $(grep note: t200.err)"
else
  bad "[threads under ulimit -v] exit $rc: $(tail -2 t200.err)"
fi

# A closed standard output neither kills the program (SIGPIPE) nor hides its status.
(sleep 0.3 && exec "$main" --replications 3 --trials 50 --sarsa.alpha 1e6 -o pipe1) | true
rc=${PIPESTATUS[0]}
[[ $rc -eq 1 && -f pipe1/summary.json ]] && ok "[diverged | true] exit 1" || bad "[diverged | true] exit $rc, expected 1"
(sleep 0.3 && exec "$main" "${short[@]}" -o pipe0) | true
rc=${PIPESTATUS[0]}
[[ $rc -eq 0 && -f pipe0/summary.json ]] && ok "[good run | true] exit 0" || bad "[good run | true] exit $rc, expected 0"

# A rerun into the folder of an earlier run: the earlier summary.json is
# removed before the run starts, so an interrupted (or failed) rerun never
# leaves it beside the new run's files.
"$main" "${short[@]}" -o rerun >/dev/null 2>&1 || bad "[rerun] first run failed"
"$main" --replications 2 --trials 100000 --threads 1 -o rerun >rerun.out 2>rerun.err &
pid=$!
sleep 1
kill -INT "$pid"
wait "$pid"
rc=$?
if [[ $rc -eq 130 && ! -e rerun/summary.json ]]; then
  ok "[rerun interrupted] exit 130, the earlier summary.json is gone"
else
  bad "[rerun interrupted] exit $rc; summary.json: $(ls rerun)"
fi

# Stale temporaries of a killed run are removed by the next run into the
# folder (a fresh one or --resume); a live process's temporaries are kept.
mkdir -p stale/replications
for f in stale/trials.csv.tmp.$dead stale/summary.json.tmp.$dead stale/replications/r0.csv.tmp.$dead \
  stale/trials.csv.tmp.$$; do
  echo partial >"$f"
done
if "$main" "${short[@]}" -o stale --resume >/dev/null 2>stale.err && [[ -f stale/summary.json ]] &&
  [[ $(cd stale && find . -name '*.tmp.*') == "./trials.csv.tmp.$$" ]]; then
  ok "[stale temporaries] removed by --resume, the live one kept"
else
  bad "[stale temporaries] left: $(cd stale && find . -name '*.tmp.*' | tr '\n' ' '); $(cat stale.err)"
fi

# A FIFO where a file is read (a checkpoint, a summary for make_report) is
# refused, not waited on.
mkdir -p fifo/replications
mkfifo fifo/replications/r0.csv fifo/summary.json
timeout 20 "$main" "${short[@]}" -o fifo --resume >fifo.out 2>fifo.err
rc=$?
if [[ $rc -eq 2 ]] && grep -q "^$name: error: 'fifo/replications/r0.csv' is not a regular file; delete it to rerun replication 0 (see --help)$" fifo.err; then
  ok "[FIFO checkpoint] $(cat fifo.err)"
else
  bad "[FIFO checkpoint] exit $rc: $(cat fifo.err)"
fi
make_report=$(dirname "$main")/report/make_report
timeout 20 "$make_report" --results fifo --no-figures >fifo.out 2>fifo.err
rc=$?
if [[ $rc -eq 1 ]] && grep -q "^make_report: fifo/summary.json is not a regular file$" fifo.err; then
  ok "[FIFO summary.json] $(cat fifo.err)"
else
  bad "[FIFO summary.json] exit $rc: $(cat fifo.err)"
fi

# reproduce: an unusable results folder is a usage error; an interrupted run
# keeps its finished configurations and --resume completes it with the same CSVs.
reproduce=$(dirname "$main")/reproduce
: >regular_file_r
"$reproduce" --quick --no-figures --results regular_file_r/sub >rq.out 2>rq.err
rc=$?
[[ $rc -eq 2 ]] && grep -q "^reproduce: error: results = regular_file_r/sub: cannot create the folder" rq.err &&
  ok "[reproduce --results under a file] $(cat rq.err)" || bad "[reproduce --results under a file] exit $rc: $(cat rq.err)"
quick=(--quick --no-figures --replications 12 --threads 1)
"$reproduce" "${quick[@]}" --results RQ >/dev/null 2>&1 || bad "[reproduce] reference run failed"
"$reproduce" "${quick[@]}" --results RI >ri.out 2>ri.err &
pid=$!
for _ in $(seq 1 500); do
  [[ $(find RI/finished -name '*.json' 2>/dev/null | wc -l) -ge 2 ]] && break
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.01
done
kill -INT "$pid"
wait "$pid"
rc=$?
kept=$(find RI/finished -name '*.json' | wc -l)
if [[ $rc -eq 130 && ! -e RI/summary.json ]] && grep -q "^reproduce: to resume: rerun the same command with --resume$" ri.err; then
  "$reproduce" "${quick[@]}" --results RI --resume >ri.out 2>ri.err
  rc=$?
  same=1
  for f in RQ/*.csv; do cmp -s "$f" "RI/$(basename "$f")" || same=0; done
  if [[ $rc -eq 0 && $same -eq 1 && -f RI/summary.json && ! -e RI/finished ]] &&
    grep -q "^reproduce: resumed: $kept configurations kept from the interrupted run$" ri.err; then
    ok "[reproduce --resume] $kept configurations kept, every CSV identical to an uninterrupted run's"
  else
    bad "[reproduce --resume] exit $rc, same CSVs $same: $(tail -2 ri.err)"
  fi
else
  bad "[reproduce interrupted] exit $rc: $(tail -2 ri.err)"
fi

# Ctrl-C in a long trial: said at once; a second Ctrl-C stops within a second.
"$main" --replications 1 --trials 1 --max_steps 100000000 --double_integrator.p_bound 1e300 \
  --double_integrator.v_bound 1e300 -o long >long.out 2>long.err &
pid=$!
sleep 0.5
kill -INT "$pid"
sleep 0.5
if grep -q "^$name: interrupt received: " long.err; then
  ok "[Ctrl-C in a long trial] $(grep 'interrupt received' long.err)"
else
  bad "[Ctrl-C in a long trial] nothing said within 0.5 s"
fi
kill -INT "$pid" 2>/dev/null
for _ in $(seq 1 10); do
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.1
done
if kill -0 "$pid" 2>/dev/null; then
  bad "[second Ctrl-C] still running after 1 s"
  kill -KILL "$pid"
fi
wait "$pid"
rc=$?
[[ $rc -eq 130 ]] && ok "[second Ctrl-C] exit 130" || bad "[second Ctrl-C] exit $rc, expected 130"

finish
