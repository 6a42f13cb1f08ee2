#!/usr/bin/env bash
# The sweep over MPI: mpirun -np 1, mpirun -np 2 and no mpirun (threads) give
# the same sweep.csv and summary.json (wall times and date aside); both
# processes run jobs; a rank killed mid-run loses no finished job, and
# --resume under mpirun completes the sweep to the same bytes.
# Usage: test_sweep_mpi.sh SWEEP MPIEXEC CONFIG_DIR
source "$(dirname "$0")/support/sweep_test.sh" sweep-mpi "$1"
mpiexec=$2
configs=$3
# As root (CI containers) Open MPI needs both variables; --oversubscribe
# allows more processes than the machine has cores.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
mpirun=("$mpiexec" --oversubscribe)
common=(--config "$configs/pendulum_cmac.ini" --skewing nonuniform
  --grid sarsa.alpha=0.05,0.1,0.2 --grid sarsa.lambda=0.5,0.9 --no-figures)
args=("${common[@]}" --replications 4 --trials 15)

# 1. Threads, one rank, two ranks: the same bytes.
"$sweep" "${args[@]}" --results T >t.out 2>t.err || fail "threads: $(tail -2 t.err)"
"${mpirun[@]}" -np 1 "$sweep" "${args[@]}" --results N1 >n1.out 2>n1.err || fail "-np 1: $(tail -5 n1.err)"
"${mpirun[@]}" -np 2 "$sweep" "${args[@]}" --results N2 >n2.out 2>n2.err || fail "-np 2: $(tail -5 n2.err)"
grep -q "on 2 processes x 1 thread$" n2.err || fail "-np 2 did not run on 2 processes: $(head -3 n2.err)"
counts=$(sed -n 's/^sweep: jobs run by each process: //p' n2.err)
[[ $counts =~ ^([0-9]+),\ ([0-9]+)$ ]] || fail "no per-process job counts: $(cat n2.err)"
[[ $((BASH_REMATCH[1] + BASH_REMATCH[2])) -eq 24 && ${BASH_REMATCH[2]} -gt 0 ]] || fail "jobs per process: $counts"
same_results T N1 "threads vs mpirun -np 1"
same_results T N2 "threads vs mpirun -np 2"
[[ $(grep -c '^sweep: ' n2.out) -eq 1 ]] || fail "-np 2 printed the result more than once: $(cat n2.out)"
echo "ok: threads, mpirun -np 1 and -np 2 give the same bytes (jobs per process with -np 2: $counts)"

# 2. Bad input under mpirun: one line, exit 2, from the coordinator only.
"${mpirun[@]}" -np 2 "$sweep" --grid sarsa.alpha=0.1,-1 --results BAD >bad.out 2>bad.err
rc=$?
[[ $rc -eq 2 ]] || fail "bad input under mpirun: exit $rc, expected 2: $(cat bad.err)"
[[ $(grep -c '^sweep: error: ' bad.err) -eq 1 ]] || fail "bad input under mpirun: $(cat bad.err)"
echo "ok: $(grep '^sweep: error: ' bad.err)"

# 3. A rank killed mid-run: the job aborts, the journal keeps every finished job, --resume completes it.
long=("${common[@]}" --replications 10 --trials 150)
"$sweep" "${long[@]}" --results U >/dev/null 2>&1 || fail "uninterrupted long sweep"
"${mpirun[@]}" -np 2 "$sweep" "${long[@]}" --results K >k.out 2>k.err &
pid=$!
for _ in $(seq 1 600); do
  [[ $(grep -c '^job ' K/jobs.journal 2>/dev/null) -ge 4 ]] && break
  sleep 0.02
done
victim=""
for p in $(pgrep -P $pid); do
  grep -qz '^OMPI_COMM_WORLD_RANK=1$' /proc/$p/environ 2>/dev/null && victim=$p
done
[[ -n $victim ]] || fail "rank 1 not found among the children of mpirun"
kill -KILL "$victim"
wait $pid
rc=$?
[[ $rc -ne 0 ]] || fail "mpirun exited 0 after a rank was killed"
kept=$(grep -c '^job ' K/jobs.journal)
[[ ! -e K/summary.json ]] || fail "summary.json written after a rank was killed"
"${mpirun[@]}" -np 2 "$sweep" "${long[@]}" --results K --resume >r.out 2>r.err || fail "resume: $(tail -3 r.err)"
grep -q "^sweep: resuming: [0-9]* of 60 jobs already finished" r.err || fail "no 'resuming' line: $(cat r.err)"
same_results K U "rank killed and resumed"
echo "ok: rank 1 killed after $kept finished jobs (mpirun exit $rc), resumed under mpirun to the same bytes"
